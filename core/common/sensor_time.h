#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>

namespace wsdf {

/// The clock of sensor measurements: nanoseconds since the Unix epoch as stamped by the drivers (or as
/// recorded in a log). The core never asks it for "now"; every time it sees comes with a measurement.
struct SensorClock {
  using rep = std::int64_t;
  using period = std::nano;
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<SensorClock>;
  static constexpr bool is_steady = false;
};

using SensorTime = SensorClock::time_point;
using SensorDuration = SensorClock::duration;

/// Seconds since the epoch (as in CARMEN and TUM files) to sensor time, rounded to the nanosecond.
inline SensorTime SensorTimeFromSeconds(double seconds) {
  return SensorTime(SensorDuration(static_cast<std::int64_t>(std::llround(seconds * 1e9))));
}

inline double ToSeconds(SensorTime t) { return static_cast<double>(t.time_since_epoch().count()) * 1e-9; }
inline double ToSeconds(SensorDuration d) { return static_cast<double>(d.count()) * 1e-9; }

}  // namespace wsdf
