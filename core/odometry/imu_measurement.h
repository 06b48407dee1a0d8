#pragma once

#include <optional>

#include <Eigen/Core>

#include "core/common/sensor_time.h"

namespace wsdf::odometry {

/// One IMU sample in the IMU's base-aligned frame (x forward, y left, z up; REP 103), SI units.
/// A CAN IMU often sends its quantities in separate messages (e.g. J1939 ARI and ACCS), so each group is
/// optional, and an axis that the sending message does not carry is NaN. Value type; thread-compatible.
struct ImuMeasurement {
  SensorTime stamp{};  ///< When the sample was received (driver stamp) or recorded.
  /// Angular velocity about x, y, z, rad/s; absent axes NaN.
  std::optional<Eigen::Vector3d> angular_velocity_rad_s{};
  /// Specific force along x, y, z, m/s^2 (gravity included, as an accelerometer reports it); absent axes NaN.
  std::optional<Eigen::Vector3d> linear_acceleration_m_s2{};
  /// Orientation as roll, pitch, yaw (rad; intrinsic Z-Y-X, REP 103 angles); absent angles NaN.
  std::optional<Eigen::Vector3d> orientation_rpy_rad{};
};

}  // namespace wsdf::odometry
