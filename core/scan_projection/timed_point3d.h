#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace wsdf {

/// One 3D LiDAR return as the core sees it: a position (metres, in whatever frame the container says:
/// the sensor frame on input to ScanProjector, the base frame after the mount transform), the laser ring
/// (0 = lowest elevation) and the firing time relative to the frame's stamp (seconds, >= 0).
/// The core does not depend on the drivers, so drivers' points are converted with ToTimedPoints().
/// Plain value type.
struct TimedPoint3d {
  float x_m = 0.0f;
  float y_m = 0.0f;
  float z_m = 0.0f;
  std::uint16_t ring = 0;
  float time_offset_s = 0.0f;  ///< Firing time minus the frame stamp, seconds.
};

/// Converts any point type with members `x_m, y_m, z_m, ring, time_offset_s` (e.g. the RoboSense driver's
/// LidarPoint) into `*out` (cleared first).
template <typename PointT>
void ToTimedPoints(std::span<const PointT> points, std::vector<TimedPoint3d>* out) {
  out->clear();
  out->reserve(points.size());
  for (const PointT& p : points) {
    out->push_back(TimedPoint3d{p.x_m, p.y_m, p.z_m, static_cast<std::uint16_t>(p.ring), p.time_offset_s});
  }
}

}  // namespace wsdf
