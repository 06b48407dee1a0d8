#include "tools/synth/carmen_motion_profile.h"

#include <algorithm>
#include <cmath>

namespace wsdf::synth {
namespace {

/// The pose reached from the origin after `tau_s` along an arc of forward speed v and yaw rate w.
Pose2D Arc(const odometry::BodyVelocity& velocity, double tau_s) {
  const double v = velocity.linear_m_s, w = velocity.yaw_rate_rad_s, theta = w * tau_s;
  if (std::abs(theta) < 1e-9) return Pose2D(v * tau_s, 0.0, theta);
  return Pose2D(v / w * std::sin(theta), v / w * (1.0 - std::cos(theta)), theta);
}

odometry::BodyVelocity ArcVelocity(const Pose2D& delta, double dt_s) {
  const double chord_m = delta.translation().norm();
  const double theta = delta.yaw();
  const double arc_m = std::abs(theta) < 1e-9 ? chord_m : chord_m * (theta / 2.0) / std::sin(theta / 2.0);
  // The chord of a forward arc points along half the heading change.
  const bool forward = chord_m == 0.0 || std::cos(std::atan2(delta.y(), delta.x()) - theta / 2.0) >= 0.0;
  return {(forward ? arc_m : -arc_m) / dt_s, theta / dt_s};
}

}  // namespace

CarmenMotionProfile::CarmenMotionProfile(const std::vector<StampedOdometry>& poses) {
  if (poses.empty()) return;
  start_ = poses.front().stamp;
  end_ = poses.front().stamp;
  double distance_m = 0.0, yaw_rad = 0.0;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const double dt_s = ToSeconds(poses[i + 1].stamp - poses[i].stamp);
    if (!(dt_s > 0.0)) {
      ++skipped_;
      continue;
    }
    Segment segment{
        poses[i].stamp,       dt_s,
        poses[i].T_odom_base, ArcVelocity(poses[i].T_odom_base.inverse() * poses[i + 1].T_odom_base, dt_s),
        distance_m,           yaw_rad};
    // Later segments start from where the arcs got to (equal to the logged pose up to rounding).
    if (!segments_.empty()) {
      const Segment& last = segments_.back();
      segment.T_odom_start = last.T_odom_start * Arc(last.velocity, last.duration_s);
    }
    distance_m += segment.velocity.linear_m_s * dt_s;
    yaw_rad += segment.velocity.yaw_rate_rad_s * dt_s;
    segments_.push_back(segment);
    end_ = poses[i + 1].stamp;
  }
}

const CarmenMotionProfile::Segment* CarmenMotionProfile::Find(SensorTime t, double* tau_s) const {
  if (segments_.empty()) return nullptr;
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](SensorTime time, const Segment& s) { return time < s.start; });
  const Segment& segment = it == segments_.begin() ? segments_.front() : *std::prev(it);
  *tau_s = std::clamp(ToSeconds(t - segment.start), 0.0, segment.duration_s);
  return &segment;
}

odometry::BodyVelocity CarmenMotionProfile::VelocityAt(SensorTime t) const {
  double tau_s = 0.0;
  const Segment* segment = Find(t, &tau_s);
  if (segment == nullptr || t < start_ || t > end_) return {};
  return segment->velocity;
}

Pose2D CarmenMotionProfile::PoseAt(SensorTime t) const {
  double tau_s = 0.0;
  const Segment* segment = Find(t, &tau_s);
  return segment == nullptr ? Pose2D() : segment->T_odom_start * Arc(segment->velocity, tau_s);
}

double CarmenMotionProfile::DistanceAt(SensorTime t) const {
  double tau_s = 0.0;
  const Segment* segment = Find(t, &tau_s);
  return segment == nullptr ? 0.0 : segment->distance_before_m + segment->velocity.linear_m_s * tau_s;
}

double CarmenMotionProfile::YawTravelAt(SensorTime t) const {
  double tau_s = 0.0;
  const Segment* segment = Find(t, &tau_s);
  return segment == nullptr ? 0.0 : segment->yaw_before_rad + segment->velocity.yaw_rate_rad_s * tau_s;
}

}  // namespace wsdf::synth
