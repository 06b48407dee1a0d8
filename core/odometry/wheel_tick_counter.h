#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace wsdf::odometry {

/// Options of WheelTickCounter.
struct WheelTickCounterOptions {
  /// Width of the encoder's free-running counter in bits (1..64); it wraps from 2^bits - 1 to 0.
  unsigned counter_bits = 16;
  /// Encoder ticks per metre of wheel travel (sign flips the direction), ticks/m.
  double ticks_per_m = 1000.0;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Counters of WheelTickCounter.
struct WheelTickCounterStats {
  std::uint64_t updates = 0;         ///< Readings given to Update().
  std::uint64_t out_of_range = 0;    ///< Readings >= 2^counter_bits, rejected.
  std::uint64_t wraps_forward = 0;   ///< Steps that crossed the top of the counter going forward.
  std::uint64_t wraps_backward = 0;  ///< Steps that crossed zero going backward.
};

/// Turns a wrapping encoder counter into travelled distance by signed modular differencing: the step
/// between two readings is taken as the shortest way round the counter, so a step of more than half the
/// counter range cannot be told from a wrap (read the counter faster than that). Not thread-safe.
class WheelTickCounter {
 public:
  /// `options` must be valid (asserted).
  explicit WheelTickCounter(const WheelTickCounterOptions& options);

  /// Distance travelled since the previous accepted reading, metres; nullopt for the first reading and for
  /// a reading outside the counter range (counted).
  std::optional<double> Update(std::uint64_t raw_ticks);

  /// Signed tick step from `previous` to `current` on a counter of `bits` bits (both < 2^bits).
  static std::int64_t SignedStep(std::uint64_t previous, std::uint64_t current, unsigned bits);

  /// Forgets the previous reading (e.g. after a timeout); the next reading starts again.
  void Reset() { previous_.reset(); }

  const WheelTickCounterStats& stats() const { return stats_; }

 private:
  WheelTickCounterOptions options_;
  std::optional<std::uint64_t> previous_;
  WheelTickCounterStats stats_;
};

}  // namespace wsdf::odometry
