#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "core/common/sensor_time.h"

namespace wsdf {

struct ClockMapperOptions {
  /// Pairs older than this (in the source clock) before the newest one are forgotten, seconds.
  double window_s = 10.0;
  /// At most one pair is kept per this interval of the target clock, seconds (thins 840 MSOP packets/s).
  double sample_interval_s = 0.01;
  /// No mapping until the window holds this many pairs ...
  std::size_t min_samples = 20;
  /// ... spanning at least this long in the source clock, seconds (the rate needs a baseline).
  double min_span_s = 0.5;
  /// A pair this far (target clock, seconds) from the fit's prediction is an outlier ...
  double jump_threshold_s = 0.25;
  /// ... and this many outliers in a row, spanning at least jump_confirm_span_s of the source clock, are a
  /// clock jump: the fit restarts from them. The span tells a step of the clock, which persists, from a
  /// burst of late pairs (a sender or a network that stalled and then caught up), which ends.
  std::size_t jump_confirm_samples = 3;
  double jump_confirm_span_s = 0.1;
  /// Map() refuses source times further than this past the newest pair, seconds (a stale fit).
  double max_extrapolation_s = 1.0;

  std::string Validate() const;
};

/// The current fit: target = target_ref + offset_s + rate * (source - source_ref).
struct ClockFit {
  SensorTime source_ref{};
  SensorTime target_ref{};
  double offset_s = 0.0;
  double rate = 1.0;  ///< Target seconds per source second (N on a replay at N×).
  std::size_t samples = 0;
};

/// Counters of ClockMapper. Every AddSample() is counted in exactly one of kept, thinned, outliers,
/// rejected; every Map() in exactly one of mapped, unmapped_no_fit, unmapped_stale.
struct ClockMapperStats {
  std::uint64_t kept = 0;             ///< Pairs added to the window.
  std::uint64_t thinned = 0;          ///< Pairs within sample_interval_s (target) of the previous kept one.
  std::uint64_t outliers = 0;         ///< Pairs off the fit by more than jump_threshold_s (not kept).
  std::uint64_t rejected = 0;         ///< Pairs with a source time older than the newest kept one.
  std::uint64_t resets = 0;           ///< Clock jumps: the fit restarted.
  std::uint64_t mapped = 0;           ///< Map() calls answered.
  std::uint64_t unmapped_no_fit = 0;  ///< Map() calls before the fit had enough pairs.
  std::uint64_t unmapped_stale = 0;   ///< Map() calls further than max_extrapolation_s past the newest pair.
};

/// Maps times of one clock (the source, e.g. the host's receive time) into another (the target, e.g. a
/// LiDAR's PTP/GPS-synchronised packet time) through a running least-squares line (offset + rate) over
/// the (source, target) pairs of a sliding window. A synchronised host gives offset ≈ 0, rate ≈ 1; an
/// unsynchronised one a constant offset; a replay at N× a rate of N. Receive jitter averages out in the
/// fit; a step of the target clock (a few consecutive pairs far off the line) restarts the fit. Pure
/// computation, not thread-safe (feed and query it from one thread).
class ClockMapper {
 public:
  /// `options` must be valid (asserted).
  explicit ClockMapper(const ClockMapperOptions& options);

  /// One pair: the same instant read in the source clock and in the target clock.
  void AddSample(SensorTime source, SensorTime target);
  /// `source` in the target clock; nullopt (counted) without a fit or past max_extrapolation_s.
  std::optional<SensorTime> Map(SensorTime source);

  /// The current fit; nullopt until there are enough pairs.
  const std::optional<ClockFit>& fit() const { return fit_; }
  const ClockMapperStats& stats() const { return stats_; }

 private:
  struct Pair {
    SensorTime source;
    SensorTime target;
  };
  void Keep(const Pair& pair);
  void Refit();
  double Residual(const Pair& pair) const;

  ClockMapperOptions options_;
  std::deque<Pair> window_;
  std::deque<Pair> pending_outliers_;
  std::optional<ClockFit> fit_;
  ClockMapperStats stats_;
};

}  // namespace wsdf
