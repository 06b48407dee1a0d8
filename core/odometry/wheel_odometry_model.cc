#include "core/odometry/wheel_odometry_model.h"

#include <cassert>
#include <cmath>

namespace wsdf::odometry {
namespace {

bool AllFinite(const WheelOdometryMeasurement& m) {
  for (const auto& value : {m.left_speed_m_s, m.right_speed_m_s, m.speed_m_s, m.steering_angle_rad}) {
    if (value && !std::isfinite(*value)) return false;
  }
  return true;
}

}  // namespace

std::string WheelOdometryModelOptions::Validate() const {
  std::string error =
      kinematics == WheelKinematics::kAckermann ? ackermann.Validate() : differential_drive.Validate();
  if (error.empty()) error = ticks.Validate();
  if (error.empty() && !(steering_timeout_s > 0.0 && std::isfinite(steering_timeout_s))) {
    error = "steering_timeout_s must be positive";
  }
  if (error.empty() && !(max_tick_interval_s > 0.0 && std::isfinite(max_tick_interval_s))) {
    error = "max_tick_interval_s must be positive";
  }
  return error;
}

WheelOdometryModel::WheelOdometryModel(const WheelOdometryModelOptions& options)
    : options_(options),
      differential_drive_(options.differential_drive),
      ackermann_(options.ackermann),
      left_counter_(options.ticks),
      right_counter_(options.ticks) {
  assert(options_.Validate().empty());
}

std::optional<BodyVelocity> WheelOdometryModel::Update(const WheelOdometryMeasurement& measurement) {
  ++stats_.measurements;
  if (!AllFinite(measurement)) {
    ++stats_.non_finite;
    return std::nullopt;
  }
  if (!AcceptSteering(measurement)) return std::nullopt;
  std::optional<double> left_m_s = measurement.left_speed_m_s;
  std::optional<double> right_m_s = measurement.right_speed_m_s;
  if (measurement.left_ticks) {
    left_m_s = TickSpeed(left_counter_, left_tick_stamp_, measurement.stamp, *measurement.left_ticks);
  }
  if (measurement.right_ticks) {
    right_m_s = TickSpeed(right_counter_, right_tick_stamp_, measurement.stamp, *measurement.right_ticks);
  }
  const bool carries_motion = measurement.left_speed_m_s || measurement.right_speed_m_s ||
                              measurement.speed_m_s || measurement.left_ticks || measurement.right_ticks;
  if (!carries_motion) {
    if (!measurement.steering_angle_rad) ++stats_.incomplete;
    return std::nullopt;
  }
  std::optional<BodyVelocity> velocity =
      FromWheelSpeeds(measurement.stamp, left_m_s, right_m_s, measurement.speed_m_s);
  if (velocity) ++stats_.velocities;
  return velocity;
}

bool WheelOdometryModel::AcceptSteering(const WheelOdometryMeasurement& measurement) {
  if (!measurement.steering_angle_rad) return true;
  if (!ackermann_.IsPlausibleSteeringAngle(*measurement.steering_angle_rad)) {
    ++stats_.bad_steering;
    return false;
  }
  steering_angle_rad_ = measurement.steering_angle_rad;
  steering_stamp_ = measurement.stamp;
  return true;
}

std::optional<double> WheelOdometryModel::TickSpeed(WheelTickCounter& counter,
                                                    std::optional<SensorTime>& previous_stamp,
                                                    SensorTime stamp, std::uint64_t ticks) {
  if (previous_stamp &&
      (stamp <= *previous_stamp || ToSeconds(stamp - *previous_stamp) > options_.max_tick_interval_s)) {
    ++stats_.tick_gaps;
    counter.Reset();
    previous_stamp.reset();
  }
  const std::uint64_t out_of_range_before = counter.stats().out_of_range;
  const std::optional<double> distance_m = counter.Update(ticks);
  if (counter.stats().out_of_range != out_of_range_before) {
    ++stats_.tick_out_of_range;
    return std::nullopt;
  }
  const std::optional<SensorTime> previous = previous_stamp;
  previous_stamp = stamp;
  if (!distance_m || !previous) return std::nullopt;
  return *distance_m / ToSeconds(stamp - *previous);
}

std::optional<BodyVelocity> WheelOdometryModel::FromWheelSpeeds(SensorTime stamp,
                                                                std::optional<double> left_m_s,
                                                                std::optional<double> right_m_s,
                                                                std::optional<double> speed_m_s) {
  if (options_.kinematics == WheelKinematics::kDifferentialDrive) {
    if (!left_m_s || !right_m_s) {
      ++stats_.incomplete;
      return std::nullopt;
    }
    return differential_drive_.FromWheelSpeeds(*left_m_s, *right_m_s);
  }
  if (!speed_m_s && left_m_s && right_m_s) speed_m_s = 0.5 * (*left_m_s + *right_m_s);
  if (!speed_m_s) {
    ++stats_.incomplete;
    return std::nullopt;
  }
  if (!steering_angle_rad_ || std::abs(ToSeconds(stamp - steering_stamp_)) > options_.steering_timeout_s) {
    ++stats_.stale_steering;
    return std::nullopt;
  }
  return ackermann_.FromSpeedAndSteering(*speed_m_s, *steering_angle_rad_);
}

}  // namespace wsdf::odometry
