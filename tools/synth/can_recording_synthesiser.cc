#include "tools/synth/can_recording_synthesiser.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>
#include <tuple>
#include <vector>

#include "drivers/can/candump_log_writer.h"

namespace wsdf::synth {

std::string CanSynthOptions::Validate() const {
  if (interface.empty() || interface.size() > 21) return "interface name must have 1..21 characters";
  if (!(periods_per_timeout >= 1.0 && periods_per_timeout <= 100.0)) {
    return "periods_per_timeout must be in [1, 100]";
  }
  if (!(gravity_m_s2 >= 0.0 && gravity_m_s2 < 20.0)) return "gravity must be in [0, 20) m/s^2";
  return {};
}

CanRecordingSynthesiser::CanRecordingSynthesiser(const CanConfig& config, const CanSynthOptions& options)
    : config_(config), options_(options), encoder_(config.map, can::OutOfRangePolicy::kSaturate) {
  assert(config_.Validate().empty());
  assert(options_.Validate().empty());
}

namespace {

/// The mean velocity over (t - period, t]: what a filtered gyro or a speed from encoder counts reports.
odometry::BodyVelocity MeanVelocity(const CarmenMotionProfile& profile, SensorTime t, SensorDuration period) {
  const double period_s = ToSeconds(period);
  return {(profile.DistanceAt(t) - profile.DistanceAt(t - period)) / period_s,
          (profile.YawTravelAt(t) - profile.YawTravelAt(t - period)) / period_s};
}

}  // namespace

odometry::ImuMeasurement CanRecordingSynthesiser::Imu(const CarmenMotionProfile& profile, SensorTime t,
                                                      SensorDuration period) const {
  const odometry::BodyVelocity velocity = MeanVelocity(profile, t, period);
  odometry::ImuMeasurement imu;
  imu.stamp = t;
  imu.angular_velocity_rad_s = Eigen::Vector3d(0.0, 0.0, velocity.yaw_rate_rad_s);
  imu.linear_acceleration_m_s2 =
      Eigen::Vector3d(0.0, velocity.linear_m_s * velocity.yaw_rate_rad_s, options_.gravity_m_s2);
  imu.orientation_rpy_rad = Eigen::Vector3d(0.0, 0.0, profile.PoseAt(t).yaw());
  return imu;
}

std::uint64_t CanRecordingSynthesiser::Ticks(double distance_m) const {
  const unsigned bits = config_.wheel_odometry.ticks.counter_bits;
  const auto ticks = std::llround(distance_m * config_.wheel_odometry.ticks.ticks_per_m);
  if (bits >= 63) return static_cast<std::uint64_t>(ticks);
  const std::int64_t modulus = std::int64_t{1} << bits;
  return static_cast<std::uint64_t>(((ticks % modulus) + modulus) % modulus);
}

odometry::WheelOdometryMeasurement CanRecordingSynthesiser::Wheel(const CarmenMotionProfile& profile,
                                                                  SensorTime t, SensorDuration period) const {
  const odometry::BodyVelocity velocity = MeanVelocity(profile, t, period);
  const double half_track_m = config_.wheel_odometry.differential_drive.track_width_m / 2.0;
  const double v = velocity.linear_m_s, w = velocity.yaw_rate_rad_s;
  odometry::WheelOdometryMeasurement wheel;
  wheel.stamp = t;
  wheel.left_speed_m_s = v - w * half_track_m;
  wheel.right_speed_m_s = v + w * half_track_m;
  wheel.speed_m_s = v;
  const auto& ackermann = config_.wheel_odometry.ackermann;
  const double max_rad = 0.95 * ackermann.max_steering_angle_rad;
  wheel.steering_angle_rad =
      std::abs(v) < 0.05 ? 0.0 : std::clamp(std::atan(w * ackermann.wheelbase_m / v), -max_rad, max_rad);
  const double distance_m = profile.DistanceAt(t), yaw_rad = profile.YawTravelAt(t);
  wheel.left_ticks = Ticks(distance_m - yaw_rad * half_track_m);
  wheel.right_ticks = Ticks(distance_m + yaw_rad * half_track_m);
  return wheel;
}

void CanRecordingSynthesiser::CountSaturation(const std::string& message, SensorTime t,
                                              const std::vector<std::string>& signals) {
  if (signals.empty()) return;
  if (stats_.saturated_frames++ == 0) stats_.first_saturated_stamp = t;
  for (const std::string& signal : signals) ++stats_.saturated_samples[message + "." + signal];
}

std::optional<std::string> CanRecordingSynthesiser::Synthesise(const CarmenMotionProfile& profile,
                                                               std::string* error) {
  if (profile.empty()) {
    *error = "the odometry has fewer than two usable poses";
    return std::nullopt;
  }
  // (stamp, message index, frame), sorted by time; the map order breaks ties.
  std::vector<std::tuple<SensorTime, std::size_t, can::CanFrame>> frames;
  std::vector<std::string> saturated;
  for (std::size_t m = 0; m < config_.map.messages.size(); ++m) {
    const can::CanMessageSpec& spec = config_.map.messages[m];
    const SensorDuration period(std::llround(spec.timeout_s / options_.periods_per_timeout * 1e9));
    for (SensorTime t = profile.start(); t <= profile.end(); t += period) {
      const bool imu = spec.Kind() == can::MessageKind::kImu;
      saturated.clear();
      const auto frame = imu ? encoder_.Encode(spec.name, Imu(profile, t, period), error, &saturated)
                             : encoder_.Encode(spec.name, Wheel(profile, t, period), error, &saturated);
      if (!frame) {
        *error = spec.name + " at " + std::to_string(ToSeconds(t)) + " s: " + *error;
        return std::nullopt;
      }
      CountSaturation(spec.name, t, saturated);
      ++(imu ? stats_.imu_frames : stats_.wheel_frames);
      frames.emplace_back(t, m, *frame);
    }
  }
  std::stable_sort(frames.begin(), frames.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
  });
  std::ostringstream text;
  can::CandumpLogWriter writer(text);
  for (const auto& [stamp, index, frame] : frames) {
    if (!writer.Write(can::CandumpRecord{options_.interface, frame})) {
      *error = "cannot format a candump line at " + std::to_string(ToSeconds(stamp)) + " s";
      return std::nullopt;
    }
  }
  return text.str();
}

}  // namespace wsdf::synth
