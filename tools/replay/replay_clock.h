#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/common/sensor_time.h"
#include "tools/replay/replay_time_map.h"

namespace wsdf::replay {

/// Paces a replay on the monotonic clock with absolute deadlines: the record stamped `log` is due at
/// start + (log − log_t0) / speed, so lateness never accumulates (no drift). Speed 0 = as fast as possible
/// (never waits). Waits sleep in slices of at most 20 ms so that a stop request ends them promptly.
/// Not thread-safe (the stop flag may be set from anywhere, e.g. a signal handler).
class ReplayClock {
 public:
  /// `speed` >= 0; `stop` must outlive the clock.
  ReplayClock(double speed, const std::atomic<bool>* stop);

  /// Fixes the origin: `log_t0` is due now. Called once, before the first Wait().
  void Start(SensorTime log_t0);
  bool started() const { return started_; }

  /// Blocks until the record stamped `log` is due (or the stop flag is set). Returns how late it is then
  /// (zero when on time, or at maximum speed).
  std::chrono::nanoseconds Wait(SensorTime log);

  /// Records that the record stamped `log` was sent now (host CLOCK_REALTIME), for time_map().
  void AddSample(SensorTime log);

  /// The mapping host CLOCK_REALTIME ↔ log time of this replay (speed 1 stands in at maximum speed), with
  /// the samples recorded.
  ReplayTimeMap time_map() const;

 private:
  double speed_;
  const std::atomic<bool>* stop_;
  bool started_ = false;
  SensorTime log_t0_{};
  std::chrono::steady_clock::time_point steady_t0_{};
  std::int64_t realtime_t0_ns_ = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> samples_;
};

}  // namespace wsdf::replay
