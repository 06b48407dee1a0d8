#include "drivers/can/can_measurement_fields.h"

#include <cmath>
#include <limits>

namespace wsdf::can {
namespace {

/// The vector and axis index an imu.* target refers to.
std::optional<Eigen::Vector3d>* ImuGroup(SignalTarget target, odometry::ImuMeasurement* imu, int* axis) {
  switch (target) {
    case SignalTarget::kImuAngularVelocityX:
      *axis = 0;
      return &imu->angular_velocity_rad_s;
    case SignalTarget::kImuAngularVelocityY:
      *axis = 1;
      return &imu->angular_velocity_rad_s;
    case SignalTarget::kImuAngularVelocityZ:
      *axis = 2;
      return &imu->angular_velocity_rad_s;
    case SignalTarget::kImuLinearAccelerationX:
      *axis = 0;
      return &imu->linear_acceleration_m_s2;
    case SignalTarget::kImuLinearAccelerationY:
      *axis = 1;
      return &imu->linear_acceleration_m_s2;
    case SignalTarget::kImuLinearAccelerationZ:
      *axis = 2;
      return &imu->linear_acceleration_m_s2;
    case SignalTarget::kImuOrientationRoll:
      *axis = 0;
      return &imu->orientation_rpy_rad;
    case SignalTarget::kImuOrientationPitch:
      *axis = 1;
      return &imu->orientation_rpy_rad;
    case SignalTarget::kImuOrientationYaw:
      *axis = 2;
      return &imu->orientation_rpy_rad;
    default:
      return nullptr;
  }
}

std::optional<double>* WheelField(SignalTarget target, odometry::WheelOdometryMeasurement* wheel) {
  switch (target) {
    case SignalTarget::kWheelLeftSpeed:
      return &wheel->left_speed_m_s;
    case SignalTarget::kWheelRightSpeed:
      return &wheel->right_speed_m_s;
    case SignalTarget::kWheelSpeed:
      return &wheel->speed_m_s;
    case SignalTarget::kWheelSteeringAngle:
      return &wheel->steering_angle_rad;
    default:
      return nullptr;
  }
}

std::optional<std::uint64_t>* TickField(SignalTarget target, odometry::WheelOdometryMeasurement* wheel) {
  if (target == SignalTarget::kWheelLeftTicks) return &wheel->left_ticks;
  if (target == SignalTarget::kWheelRightTicks) return &wheel->right_ticks;
  return nullptr;
}

}  // namespace

void SetImuField(SignalTarget target, double value_si, odometry::ImuMeasurement* imu) {
  int axis = 0;
  std::optional<Eigen::Vector3d>* group = ImuGroup(target, imu, &axis);
  if (group == nullptr) return;
  if (!*group) *group = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  (**group)(axis) = value_si;
}

std::optional<double> GetImuField(const odometry::ImuMeasurement& imu, SignalTarget target) {
  int axis = 0;
  odometry::ImuMeasurement copy = imu;
  const std::optional<Eigen::Vector3d>* group = ImuGroup(target, &copy, &axis);
  if (group == nullptr || !*group || std::isnan((**group)(axis))) return std::nullopt;
  return (**group)(axis);
}

void SetWheelField(SignalTarget target, double value_si, odometry::WheelOdometryMeasurement* wheel) {
  if (std::optional<double>* field = WheelField(target, wheel)) *field = value_si;
}

std::optional<double> GetWheelField(const odometry::WheelOdometryMeasurement& wheel, SignalTarget target) {
  odometry::WheelOdometryMeasurement copy = wheel;
  const std::optional<double>* field = WheelField(target, &copy);
  return field != nullptr ? *field : std::nullopt;
}

void SetWheelTicks(SignalTarget target, std::uint64_t ticks, odometry::WheelOdometryMeasurement* wheel) {
  if (std::optional<std::uint64_t>* field = TickField(target, wheel)) *field = ticks;
}

std::optional<std::uint64_t> GetWheelTicks(const odometry::WheelOdometryMeasurement& wheel,
                                           SignalTarget target) {
  odometry::WheelOdometryMeasurement copy = wheel;
  const std::optional<std::uint64_t>* field = TickField(target, &copy);
  return field != nullptr ? *field : std::nullopt;
}

}  // namespace wsdf::can
