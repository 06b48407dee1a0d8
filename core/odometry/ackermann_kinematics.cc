#include "core/odometry/ackermann_kinematics.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace wsdf::odometry {

std::string AckermannOptions::Validate() const {
  if (!std::isfinite(wheelbase_m) || wheelbase_m <= 0.0) {
    return "wheelbase_m must be a positive finite number of metres";
  }
  if (!std::isfinite(max_steering_angle_rad) || max_steering_angle_rad <= 0.0 ||
      max_steering_angle_rad >= 0.5 * std::numbers::pi) {
    return "max_steering_angle_rad must be in (0, pi/2)";
  }
  return {};
}

AckermannKinematics::AckermannKinematics(const AckermannOptions& options) : options_(options) {
  assert(options_.Validate().empty());
}

bool AckermannKinematics::IsPlausibleSteeringAngle(double steering_angle_rad) const {
  return std::isfinite(steering_angle_rad) && std::abs(steering_angle_rad) <= options_.max_steering_angle_rad;
}

BodyVelocity AckermannKinematics::FromSpeedAndSteering(double speed_m_s, double steering_angle_rad) const {
  return BodyVelocity{.linear_m_s = speed_m_s,
                      .yaw_rate_rad_s = speed_m_s * std::tan(steering_angle_rad) / options_.wheelbase_m};
}

double AckermannKinematics::SteeringAngleFor(double speed_m_s, double yaw_rate_rad_s) const {
  if (speed_m_s == 0.0) return 0.0;
  return std::atan(yaw_rate_rad_s * options_.wheelbase_m / speed_m_s);
}

}  // namespace wsdf::odometry
