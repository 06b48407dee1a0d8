#pragma once

namespace wsdf::odometry {

/// The planar velocity of the robot's base frame (x forward, y left, z up; REP 103), expressed in the base
/// frame: forward speed and yaw rate. A no-side-slip model, so there is no lateral component.
/// Value type; thread-compatible.
struct BodyVelocity {
  double linear_m_s = 0.0;      ///< Forward speed of the base frame origin, m/s (negative when reversing).
  double yaw_rate_rad_s = 0.0;  ///< Rotation rate about z, rad/s, counter-clockwise positive.
};

}  // namespace wsdf::odometry
