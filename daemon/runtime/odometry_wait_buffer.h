#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/common/sensor_time.h"
#include "daemon/runtime/sensor_event.h"

namespace wsdf::runtime {

/// Counters of an OdometryWaitBuffer. Every frame released is counted in exactly one of the released_*.
struct OdometryWaitStats {
  std::uint64_t frames = 0;             ///< Frames taken.
  std::uint64_t released_covered = 0;   ///< Released once the odometry covered their last point.
  std::uint64_t released_timeout = 0;   ///< Released uncovered after max_wait (CAN late, or silent).
  std::uint64_t released_overflow = 0;  ///< Released uncovered because the buffer was full.
  std::uint64_t released_flush = 0;     ///< Released uncovered by Flush() (end of input).
};

/// Holds LiDAR frames on the front-end thread until the CAN odometry covers their last point, so that a
/// frame is de-skewed and paired with odometry by interpolation only, never by an extrapolation that
/// depends on whether the CAN frames of its last milliseconds were already received: the same frames and
/// CAN stamps give the same scans whatever the thread timing or replay speed (wsdf-offline applies the
/// same rule to its merged input). A frame is released uncovered after `max_wait` (host time) or when
/// the buffer is full. A ring of reused slots: no allocation in steady state. Not thread-safe.
class OdometryWaitBuffer {
 public:
  using Clock = std::chrono::steady_clock;
  /// `covers(stamp)`: whether the odometry reaches `stamp` now.
  using CoversFn = std::function<bool(SensorTime)>;

  OdometryWaitBuffer(std::size_t capacity, Clock::duration max_wait);

  /// Takes the LiDAR event (swapped out: `*event` holds a spare slot afterwards), which will be ready once
  /// the odometry covers `needed_until` (SensorToScan::OdometryNeededUntil). The buffer must not be full
  /// (asserted): PopReady() first.
  void Push(SensorEvent* event, SensorTime needed_until, Clock::time_point now);

  /// Swaps the oldest frame into `*out` when it is ready: covered, waited max_wait, or the buffer is
  /// full. Frames leave in arrival order. False when nothing is ready.
  bool PopReady(const CoversFn& covers, Clock::time_point now, SensorEvent* out);

  /// Swaps the oldest frame into `*out` whatever its state (end of input); false when empty.
  bool Flush(SensorEvent* out);

  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == slots_.size(); }
  std::size_t size() const { return size_; }
  const OdometryWaitStats& stats() const { return stats_; }

 private:
  struct Slot {
    SensorEvent event;
    SensorTime needed_until{};
    Clock::time_point arrived{};
  };
  void PopInto(SensorEvent* out);

  std::vector<Slot> slots_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  Clock::duration max_wait_;
  OdometryWaitStats stats_;
};

}  // namespace wsdf::runtime
