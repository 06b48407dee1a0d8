#include "core/odometry/odometry_integrator.h"

#include <cassert>
#include <cmath>

namespace wsdf::odometry {
namespace {

/// Below this |yaw rate * dt| (rad) an arc is integrated as a straight segment, avoiding 0/0.
constexpr double kStraightLineTurnRad = 1e-9;

bool IsFinite(const BodyVelocity& v) {
  return std::isfinite(v.linear_m_s) && std::isfinite(v.yaw_rate_rad_s);
}

}  // namespace

std::string OdometryIntegratorOptions::Validate() const {
  if (buffer_capacity < 2) return "buffer_capacity must be at least 2";
  if (!(imu_yaw_rate_weight >= 0.0 && imu_yaw_rate_weight <= 1.0))
    return "imu_yaw_rate_weight must be in [0, 1]";
  if (!(imu_timeout_s > 0.0 && std::isfinite(imu_timeout_s))) return "imu_timeout_s must be positive";
  if (!(max_step_s > 0.0 && std::isfinite(max_step_s))) return "max_step_s must be positive";
  return {};
}

OdometryIntegrator::OdometryIntegrator(const OdometryIntegratorOptions& options)
    : options_(options), poses_(options.buffer_capacity) {
  assert(options_.Validate().empty());
}

bool OdometryIntegrator::AddWheelVelocity(SensorTime stamp, const BodyVelocity& velocity) {
  if (!IsFinite(velocity)) {
    ++stats_.non_finite;
    return false;
  }
  if (last_wheel_stamp_ && stamp <= *last_wheel_stamp_) {
    ++stats_.out_of_order_wheel;
    return false;
  }
  ++stats_.wheel_samples;
  if (last_wheel_stamp_) {
    const double dt_s = ToSeconds(stamp - *last_wheel_stamp_);
    if (dt_s > options_.max_step_s) {
      ++stats_.gaps;
    } else {
      const double speed_m_s = 0.5 * (last_velocity_.linear_m_s + velocity.linear_m_s);
      const double wheel_yaw_rate = 0.5 * (last_velocity_.yaw_rate_rad_s + velocity.yaw_rate_rad_s);
      pose_ = IntegrateArc(pose_, speed_m_s, StepYawRate(wheel_yaw_rate, stamp), dt_s);
    }
  }
  imu_yaw_rate_sum_rad_s_ = 0.0;
  imu_yaw_rate_count_ = 0;
  last_wheel_stamp_ = stamp;
  last_velocity_ = velocity;
  poses_.Push(stamp, pose_);
  return true;
}

bool OdometryIntegrator::AddImu(const ImuMeasurement& imu) {
  if (!imu.angular_velocity_rad_s || !std::isfinite(imu.angular_velocity_rad_s->z())) {
    ++stats_.imu_without_yaw_rate;
    return false;
  }
  if ((last_imu_stamp_ && imu.stamp <= *last_imu_stamp_) ||
      (last_wheel_stamp_ && imu.stamp <= *last_wheel_stamp_)) {
    ++stats_.stale_imu;
    return false;
  }
  ++stats_.imu_samples;
  last_imu_stamp_ = imu.stamp;
  last_imu_yaw_rate_rad_s_ = imu.angular_velocity_rad_s->z();
  imu_yaw_rate_sum_rad_s_ += last_imu_yaw_rate_rad_s_;
  ++imu_yaw_rate_count_;
  return true;
}

std::optional<Pose2D> OdometryIntegrator::Increment(SensorTime from, SensorTime to) const {
  const std::optional<Pose2D> T_odom_from = PoseAt(from);
  const std::optional<Pose2D> T_odom_to = PoseAt(to);
  if (!T_odom_from || !T_odom_to) return std::nullopt;
  return T_odom_from->inverse() * *T_odom_to;
}

std::optional<TimedPose> OdometryIntegrator::Latest() const {
  if (poses_.empty()) return std::nullopt;
  return poses_.newest();
}

double OdometryIntegrator::StepYawRate(double wheel_yaw_rate_rad_s, SensorTime step_end) {
  std::optional<double> imu_yaw_rate_rad_s;
  if (imu_yaw_rate_count_ > 0) {
    imu_yaw_rate_rad_s = imu_yaw_rate_sum_rad_s_ / static_cast<double>(imu_yaw_rate_count_);
  } else if (last_imu_stamp_ && ToSeconds(step_end - *last_imu_stamp_) <= options_.imu_timeout_s) {
    imu_yaw_rate_rad_s = last_imu_yaw_rate_rad_s_;
  }
  if (!imu_yaw_rate_rad_s || options_.imu_yaw_rate_weight == 0.0) {
    ++stats_.wheel_only_steps;
    return wheel_yaw_rate_rad_s;
  }
  ++stats_.imu_fused_steps;
  const double w = options_.imu_yaw_rate_weight;
  return w * *imu_yaw_rate_rad_s + (1.0 - w) * wheel_yaw_rate_rad_s;
}

Pose2D OdometryIntegrator::IntegrateArc(const Pose2D& start, double speed_m_s, double yaw_rate_rad_s,
                                        double dt_s) {
  const double turn_rad = yaw_rate_rad_s * dt_s;
  const double distance_m = speed_m_s * dt_s;
  Pose2D T_start_end;
  if (std::abs(turn_rad) < kStraightLineTurnRad) {
    T_start_end = Pose2D(distance_m, 0.0, turn_rad);
  } else {
    const double radius_m = distance_m / turn_rad;
    T_start_end = Pose2D(radius_m * std::sin(turn_rad), radius_m * (1.0 - std::cos(turn_rad)), turn_rad);
  }
  return start * T_start_end;
}

}  // namespace wsdf::odometry
