#include "core/scan_projection/sensor_mount.h"

#include <array>
#include <cmath>
#include <numbers>

namespace wsdf {

Eigen::Isometry3d SensorMount::T_base_sensor() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  T.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

std::string SensorMount::Validate() const {
  for (const double v : std::array{x_m, y_m, z_m}) {
    if (!std::isfinite(v) || std::abs(v) > 100.0) return "mount translation must be finite and within 100 m";
  }
  for (const double a : std::array{roll_rad, pitch_rad, yaw_rad}) {
    if (!std::isfinite(a) || std::abs(a) > 2.0 * std::numbers::pi) {
      return "mount angles must be finite and within ±2π rad";
    }
  }
  return {};
}

}  // namespace wsdf
