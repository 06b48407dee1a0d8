#pragma once

#include <string>

#include "core/odometry/body_velocity.h"

namespace wsdf::odometry {

/// Options of AckermannKinematics. The default wheelbase is the paper's robot (0.9 m).
struct AckermannOptions {
  /// Distance between the front and rear axles, metres.
  double wheelbase_m = 0.9;
  /// Largest plausible virtual steering angle magnitude, rad; larger readings are rejected as bad input.
  double max_steering_angle_rad = 0.8;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Ackermann (bicycle-model) kinematics with the base frame origin at the rear axle centre, where the
/// velocity has no lateral component: yaw rate = v * tan(steering) / wheelbase. The steering angle is the
/// virtual centre front wheel angle, rad, positive to the left. Pure; thread-compatible.
class AckermannKinematics {
 public:
  /// `options` must be valid (asserted).
  explicit AckermannKinematics(const AckermannOptions& options);

  /// True when |steering_angle_rad| is finite and within max_steering_angle_rad.
  bool IsPlausibleSteeringAngle(double steering_angle_rad) const;

  /// Body velocity from the rear axle centre speed (m/s) and the steering angle (rad).
  BodyVelocity FromSpeedAndSteering(double speed_m_s, double steering_angle_rad) const;

  /// Steering angle (rad) that turns at `yaw_rate_rad_s` at `speed_m_s`; 0 when the speed is 0.
  double SteeringAngleFor(double speed_m_s, double yaw_rate_rad_s) const;

 private:
  AckermannOptions options_;
};

}  // namespace wsdf::odometry
