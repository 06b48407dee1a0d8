#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace wsdf {

/// Wraps an angle to (-pi, pi].
inline double NormalizeAngle(double angle_rad) {
  angle_rad = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  return angle_rad <= -std::numbers::pi ? angle_rad + 2.0 * std::numbers::pi : angle_rad;
}

/// A rigid transform in SE(2). Named after the frames it maps between, e.g. `T_map_scan` takes points
/// from the scan frame to the map frame. Value type; thread-compatible.
class Pose2D {
 public:
  Pose2D() = default;
  Pose2D(double x_m, double y_m, double yaw_rad)
      : translation_m_(x_m, y_m), yaw_rad_(NormalizeAngle(yaw_rad)) {}
  Pose2D(const Eigen::Vector2d& translation_m, double yaw_rad)
      : translation_m_(translation_m), yaw_rad_(NormalizeAngle(yaw_rad)) {}

  double x() const { return translation_m_.x(); }
  double y() const { return translation_m_.y(); }
  double yaw() const { return yaw_rad_; }
  const Eigen::Vector2d& translation() const { return translation_m_; }
  Eigen::Matrix2d rotation() const {
    const double c = std::cos(yaw_rad_), s = std::sin(yaw_rad_);
    return (Eigen::Matrix2d() << c, -s, s, c).finished();
  }

  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const {
    return rotation() * point + translation_m_;
  }
  Pose2D operator*(const Pose2D& other) const {
    return Pose2D(rotation() * other.translation_m_ + translation_m_, yaw_rad_ + other.yaw_rad_);
  }
  Pose2D inverse() const { return Pose2D(-(rotation().transpose() * translation_m_), -yaw_rad_); }

 private:
  Eigen::Vector2d translation_m_ = Eigen::Vector2d::Zero();
  double yaw_rad_ = 0.0;
};

/// Interpolates between two poses: fraction 0 gives `a`, 1 gives `b`; the yaw takes the short way round.
inline Pose2D Interpolate(const Pose2D& a, const Pose2D& b, double fraction) {
  return Pose2D(a.translation() + fraction * (b.translation() - a.translation()),
                a.yaw() + fraction * NormalizeAngle(b.yaw() - a.yaw()));
}

}  // namespace wsdf
