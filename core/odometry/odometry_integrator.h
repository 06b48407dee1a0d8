#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/odometry/body_velocity.h"
#include "core/odometry/imu_measurement.h"
#include "core/odometry/timed_pose_buffer.h"

namespace wsdf::odometry {

/// Options of OdometryIntegrator.
struct OdometryIntegratorOptions {
  /// Poses kept for PoseAt()/Increment() queries; one per wheel velocity sample (at 100 Hz, 20 s).
  std::size_t buffer_capacity = 2000;
  /// Weight in [0, 1] of the IMU yaw rate against the wheel yaw rate when the IMU is fresh: 1 uses the
  /// gyro alone (it does not slip), 0 ignores the IMU.
  double imu_yaw_rate_weight = 1.0;
  /// The IMU counts as fresh for a wheel step when it delivered a yaw rate within the step or at most this
  /// long (s) before its end; otherwise the wheel yaw rate is used alone.
  double imu_timeout_s = 0.1;
  /// A step between wheel samples longer than this (s) integrates no motion (data gap; counted).
  double max_step_s = 0.5;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Counters of OdometryIntegrator.
struct OdometryIntegratorStats {
  std::uint64_t wheel_samples = 0;       ///< Wheel velocities accepted.
  std::uint64_t imu_samples = 0;         ///< IMU yaw rates accepted.
  std::uint64_t out_of_order_wheel = 0;  ///< Wheel velocities not newer than the previous one, rejected.
  std::uint64_t stale_imu = 0;  ///< IMU samples not newer than the last integrated step or IMU sample.
  std::uint64_t imu_without_yaw_rate = 0;  ///< IMU samples without a finite z angular velocity, ignored.
  std::uint64_t non_finite = 0;            ///< Wheel velocities with NaN/inf, rejected.
  std::uint64_t gaps = 0;                  ///< Steps longer than max_step_s, integrated as standing still.
  std::uint64_t imu_fused_steps = 0;       ///< Steps that used the IMU yaw rate.
  std::uint64_t wheel_only_steps = 0;      ///< Steps that used the wheel yaw rate alone.
};

/// Dead reckoning in the odom frame: integrates the forward speed from the wheels and a yaw rate fused
/// from the IMU gyro (when fresh) and the wheels, along circular arcs between consecutive wheel samples
/// (trapezoidal speeds). Keeps a bounded buffer of T_odom_base poses, queried at any time inside it by
/// interpolation. The first wheel sample defines the odom frame origin (identity pose). Inputs must come in
/// time order per sensor; late ones are rejected and counted. Pure; not thread-safe.
class OdometryIntegrator {
 public:
  /// `options` must be valid (asserted).
  explicit OdometryIntegrator(const OdometryIntegratorOptions& options);

  /// Adds a wheel velocity sample and integrates up to its stamp. False when rejected (counted).
  bool AddWheelVelocity(SensorTime stamp, const BodyVelocity& velocity);

  /// Adds an IMU sample; only the z angular velocity is used. False when rejected or ignored (counted).
  bool AddImu(const ImuMeasurement& imu);

  /// T_odom_base at `stamp`, interpolated; nullopt outside the buffered span.
  std::optional<Pose2D> PoseAt(SensorTime stamp) const { return poses_.PoseAt(stamp); }

  /// The motion from `from` to `to` as T_base(from)_base(to); nullopt unless both are inside the buffer.
  std::optional<Pose2D> Increment(SensorTime from, SensorTime to) const;

  /// The newest integrated pose; nullopt before the first wheel sample.
  std::optional<TimedPose> Latest() const;

  const OdometryIntegratorStats& stats() const { return stats_; }

 private:
  double StepYawRate(double wheel_yaw_rate_rad_s, SensorTime step_end);
  static Pose2D IntegrateArc(const Pose2D& start, double speed_m_s, double yaw_rate_rad_s, double dt_s);

  OdometryIntegratorOptions options_;
  TimedPoseBuffer poses_;
  std::optional<SensorTime> last_wheel_stamp_;
  BodyVelocity last_velocity_;
  Pose2D pose_;
  std::optional<SensorTime> last_imu_stamp_;
  double last_imu_yaw_rate_rad_s_ = 0.0;
  double imu_yaw_rate_sum_rad_s_ = 0.0;  ///< Sum of yaw rates received within the current step.
  int imu_yaw_rate_count_ = 0;
  OdometryIntegratorStats stats_;
};

}  // namespace wsdf::odometry
