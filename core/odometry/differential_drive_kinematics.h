#pragma once

#include <string>

#include "core/odometry/body_velocity.h"

namespace wsdf::odometry {

/// Options of DifferentialDriveKinematics.
struct DifferentialDriveOptions {
  /// Distance between the left and right wheel contact points, metres.
  double track_width_m = 0.5;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Differential-drive (unicycle) kinematics: the base frame origin is midway between the two wheels.
/// Pure; thread-compatible.
class DifferentialDriveKinematics {
 public:
  /// `options` must be valid (asserted).
  explicit DifferentialDriveKinematics(const DifferentialDriveOptions& options);

  /// Body velocity from the left and right wheel ground speeds (m/s).
  BodyVelocity FromWheelSpeeds(double left_m_s, double right_m_s) const;

  /// Left and right wheel speeds (m/s) that produce `velocity`; the inverse of FromWheelSpeeds.
  void ToWheelSpeeds(const BodyVelocity& velocity, double* left_m_s, double* right_m_s) const;

 private:
  DifferentialDriveOptions options_;
};

}  // namespace wsdf::odometry
