#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/odometry/ackermann_kinematics.h"
#include "core/odometry/body_velocity.h"
#include "core/odometry/differential_drive_kinematics.h"
#include "core/odometry/wheel_odometry_measurement.h"
#include "core/odometry/wheel_tick_counter.h"

namespace wsdf::odometry {

/// Which kinematic model turns wheel readings into a body velocity.
enum class WheelKinematics {
  kDifferentialDrive,  ///< Left/right wheel speeds (or ticks), DifferentialDriveOptions.
  kAckermann,          ///< Rear axle speed (or mean of rear wheels, or ticks) plus steering angle.
};

/// Options of WheelOdometryModel.
struct WheelOdometryModelOptions {
  /// Kinematic model of the robot.
  WheelKinematics kinematics = WheelKinematics::kAckermann;
  /// Used for kDifferentialDrive.
  DifferentialDriveOptions differential_drive;
  /// Used for kAckermann (default wheelbase 0.9 m, the paper's robot).
  AckermannOptions ackermann;
  /// Encoder counters, when the robot reports ticks instead of speeds.
  WheelTickCounterOptions ticks;
  /// A steering angle stamped further than this (s) from a speed is not used with it; the speed is dropped.
  double steering_timeout_s = 0.5;
  /// Two tick readings further apart than this (s) do not give a speed; counting restarts.
  double max_tick_interval_s = 0.5;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Counters of WheelOdometryModel.
struct WheelOdometryModelStats {
  std::uint64_t measurements = 0;       ///< Calls to Update().
  std::uint64_t velocities = 0;         ///< Body velocities produced.
  std::uint64_t non_finite = 0;         ///< Readings with NaN/inf values, rejected.
  std::uint64_t bad_steering = 0;       ///< Implausible steering angles, rejected.
  std::uint64_t stale_steering = 0;     ///< Speeds held back because no fresh steering angle was known.
  std::uint64_t tick_gaps = 0;          ///< Tick readings too far apart (or out of order) to give a speed.
  std::uint64_t tick_out_of_range = 0;  ///< Tick readings beyond the counter width, rejected.
  /// Measurements without the quantities the model needs (includes the first reading of each counter).
  std::uint64_t incomplete = 0;
};

/// Combines wheel-odometry messages (speeds, steering angle, tick counters) into body velocities with the
/// configured kinematics. Remembers the latest steering angle and tick readings across messages.
/// Not thread-safe.
class WheelOdometryModel {
 public:
  /// `options` must be valid (asserted).
  explicit WheelOdometryModel(const WheelOdometryModelOptions& options);

  /// The body velocity at `measurement.stamp` when the measurement (with remembered state) determines
  /// one; nullopt otherwise (the reason is counted unless the message only carried a steering angle).
  std::optional<BodyVelocity> Update(const WheelOdometryMeasurement& measurement);

  const WheelOdometryModelStats& stats() const { return stats_; }

 private:
  bool AcceptSteering(const WheelOdometryMeasurement& measurement);
  std::optional<double> TickSpeed(WheelTickCounter& counter, std::optional<SensorTime>& previous_stamp,
                                  SensorTime stamp, std::uint64_t ticks);
  std::optional<BodyVelocity> FromWheelSpeeds(SensorTime stamp, std::optional<double> left_m_s,
                                              std::optional<double> right_m_s,
                                              std::optional<double> speed_m_s);

  WheelOdometryModelOptions options_;
  DifferentialDriveKinematics differential_drive_;
  AckermannKinematics ackermann_;
  WheelTickCounter left_counter_;
  WheelTickCounter right_counter_;
  std::optional<SensorTime> left_tick_stamp_;
  std::optional<SensorTime> right_tick_stamp_;
  std::optional<double> steering_angle_rad_;
  SensorTime steering_stamp_{};
  WheelOdometryModelStats stats_;
};

}  // namespace wsdf::odometry
