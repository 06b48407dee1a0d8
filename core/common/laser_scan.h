#pragma once

#include <vector>

#include "core/common/sensor_time.h"

namespace wsdf {

/// One planar range scan in the sensor frame (x forward, y left, z up; REP 103). Beam i points at
/// `angle_min_rad + i * angle_increment_rad`. Ranges are as measured: invalid values (NaN, inf, negative,
/// beyond `range_max_m`) are kept here and filtered, and counted, by ScanFilter.
struct LaserScan {
  SensorTime stamp{};                ///< Time of the scan (for a 2D lidar log: the message stamp).
  double angle_min_rad = 0.0;        ///< Angle of the first beam.
  double angle_increment_rad = 0.0;  ///< Angle between consecutive beams.
  double range_max_m = 0.0;          ///< The sensor's "no return" range; readings at or above it are no hit.
  std::vector<float> ranges_m;       ///< One range per beam, metres.
};

}  // namespace wsdf
