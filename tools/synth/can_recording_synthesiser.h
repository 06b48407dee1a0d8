#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "daemon/config/can_config.h"
#include "drivers/can/can_message_encoder.h"
#include "tools/synth/carmen_motion_profile.h"

namespace wsdf::synth {

/// Options of CanRecordingSynthesiser.
struct CanSynthOptions {
  /// Interface name written into every candump line.
  std::string interface = "can0";
  /// Each message is sent at periods_per_timeout / timeout_s
  /// Hz: a message times out after this many missed periods. 5 reproduces the rates config/can/example.yaml
  /// documents (timeout 0.05 s → 100 Hz, 0.1 s → 50 Hz, 0.5 s → 10 Hz).
  double periods_per_timeout = 5.0;
  /// Specific force of gravity written on the IMU z axis, m/s².
  double gravity_m_s2 = 9.80665;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Counters of one Synthesise() call.
struct CanSynthStats {
  std::uint64_t imu_frames = 0;
  std::uint64_t wheel_frames = 0;
  /// Frames with at least one value clipped at the end of its signal's range.
  std::uint64_t saturated_frames = 0;
  /// Clipped samples per signal, keyed "message.signal".
  std::map<std::string, std::uint64_t> saturated_samples;
  /// Stamp of the first clipped frame (meaningful when saturated_frames > 0).
  SensorTime first_saturated_stamp{};
};

/// Synthesises a candump log of the IMU and wheel messages of a CAN map from a motion profile, through
/// CanMessageEncoder and CandumpLogWriter (the same signal definitions the daemon decodes with). Every
/// message of the map is sent periodically from the profile's start to its end; rates and speeds are the
/// profile's MEAN over the message period before the stamp (as a filtered gyro or a speed from encoder counts
/// reports them; it also lets the integrator reproduce the profile without accumulating discretisation error
/// at the profile's velocity steps): IMU angular velocity (0, 0, yaw rate), specific force (0, v·yaw rate,
/// g), orientation (0, 0, odometry yaw); wheel left/right speeds v ∓ yaw rate·track/2 (track = the config's
/// differential-drive track width), rear-axle speed v, Ackermann steering atan(yaw rate·wheelbase / v)
/// (0 below 5 cm/s, clamped to 95 % of the configured maximum: turns on the spot are carried by the gyro),
/// and tick counters from the distance each wheel travelled. A value beyond its signal's range is sent as
/// the end of the range and counted (CanSynthStats::saturated_*), as a real sensor clips: a CARMEN log's
/// odometry can jump (mit-csail at 1134864967.7 s needs 407 deg/s, beyond the J1939 gyro's 262 deg/s).
/// Not thread-safe.
class CanRecordingSynthesiser {
 public:
  /// `config` and `options` must be valid (asserted).
  CanRecordingSynthesiser(const CanConfig& config, const CanSynthOptions& options);

  /// The candump text; nullopt with `*error` when the profile is empty or a value is not finite.
  std::optional<std::string> Synthesise(const CarmenMotionProfile& profile, std::string* error);

  const CanSynthStats& stats() const { return stats_; }

 private:
  odometry::ImuMeasurement Imu(const CarmenMotionProfile& profile, SensorTime t, SensorDuration period) const;
  odometry::WheelOdometryMeasurement Wheel(const CarmenMotionProfile& profile, SensorTime t,
                                           SensorDuration period) const;
  std::uint64_t Ticks(double distance_m) const;
  void CountSaturation(const std::string& message, SensorTime t, const std::vector<std::string>& signals);

  CanConfig config_;
  CanSynthOptions options_;
  can::CanMessageEncoder encoder_;
  CanSynthStats stats_;
};

}  // namespace wsdf::synth
