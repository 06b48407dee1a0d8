#pragma once

#include <string>

#include <Eigen/Geometry>

namespace wsdf {

/// Where a 3D sensor is mounted on the robot: T_base_sensor as a translation (metres) and intrinsic
/// Z-Y-X Euler angles (yaw, then pitch, then roll; radians, REP 103). Base frame: x forward, y left, z up,
/// origin on the ground plane below the rear axle centre (or wherever the odometry puts it).
/// Value type; thread-compatible.
struct SensorMount {
  double x_m = 0.0;        ///< Sensor origin in the base frame, forward, metres.
  double y_m = 0.0;        ///< Sensor origin in the base frame, left, metres.
  double z_m = 0.0;        ///< Sensor origin in the base frame, up, metres.
  double roll_rad = 0.0;   ///< Rotation about the sensor's x axis, radians.
  double pitch_rad = 0.0;  ///< Rotation about y, radians.
  double yaw_rad = 0.0;    ///< Rotation about z, radians.

  /// The rigid transform taking sensor-frame points to the base frame.
  Eigen::Isometry3d T_base_sensor() const;

  /// Empty when every value is finite, |translation| <= 100 m and the angles are within ±2π.
  std::string Validate() const;
};

}  // namespace wsdf
