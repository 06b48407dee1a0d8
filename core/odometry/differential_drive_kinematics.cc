#include "core/odometry/differential_drive_kinematics.h"

#include <cassert>
#include <cmath>

namespace wsdf::odometry {

std::string DifferentialDriveOptions::Validate() const {
  if (!std::isfinite(track_width_m) || track_width_m <= 0.0) {
    return "track_width_m must be a positive finite number of metres";
  }
  return {};
}

DifferentialDriveKinematics::DifferentialDriveKinematics(const DifferentialDriveOptions& options)
    : options_(options) {
  assert(options_.Validate().empty());
}

BodyVelocity DifferentialDriveKinematics::FromWheelSpeeds(double left_m_s, double right_m_s) const {
  return BodyVelocity{.linear_m_s = 0.5 * (left_m_s + right_m_s),
                      .yaw_rate_rad_s = (right_m_s - left_m_s) / options_.track_width_m};
}

void DifferentialDriveKinematics::ToWheelSpeeds(const BodyVelocity& velocity, double* left_m_s,
                                                double* right_m_s) const {
  const double half_difference_m_s = 0.5 * velocity.yaw_rate_rad_s * options_.track_width_m;
  *left_m_s = velocity.linear_m_s - half_difference_m_s;
  *right_m_s = velocity.linear_m_s + half_difference_m_s;
}

}  // namespace wsdf::odometry
