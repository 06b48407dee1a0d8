#pragma once

#include <cstdint>

namespace wsdf {

/// One 3D LiDAR return in the sensor frame (x forward = azimuth 0, y left, z up; REP 103), metres.
/// `time_offset_s` is relative to the stamp of the frame (or packet) that holds the point.
/// Plain value type.
struct LidarPoint {
  float x_m = 0.0f;
  float y_m = 0.0f;
  float z_m = 0.0f;
  float intensity = 0.0f;      ///< Reflectivity as sent by the sensor (0..255), unitless.
  std::uint16_t ring = 0;      ///< Laser rank by elevation, 0 = lowest.
  float time_offset_s = 0.0f;  ///< Firing time minus the container's stamp, seconds.
};

}  // namespace wsdf
