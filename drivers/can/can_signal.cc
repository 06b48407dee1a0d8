#include "drivers/can/can_signal.h"

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "drivers/can/can_signal_codec.h"

namespace wsdf::can {
namespace {

constexpr std::array<std::pair<SignalTarget, std::string_view>, 16> kTargetNames{{
    {SignalTarget::kNone, "none"},
    {SignalTarget::kImuAngularVelocityX, "imu.angular_velocity.x"},
    {SignalTarget::kImuAngularVelocityY, "imu.angular_velocity.y"},
    {SignalTarget::kImuAngularVelocityZ, "imu.angular_velocity.z"},
    {SignalTarget::kImuLinearAccelerationX, "imu.linear_acceleration.x"},
    {SignalTarget::kImuLinearAccelerationY, "imu.linear_acceleration.y"},
    {SignalTarget::kImuLinearAccelerationZ, "imu.linear_acceleration.z"},
    {SignalTarget::kImuOrientationRoll, "imu.orientation.roll"},
    {SignalTarget::kImuOrientationPitch, "imu.orientation.pitch"},
    {SignalTarget::kImuOrientationYaw, "imu.orientation.yaw"},
    {SignalTarget::kWheelLeftSpeed, "wheel.left_speed"},
    {SignalTarget::kWheelRightSpeed, "wheel.right_speed"},
    {SignalTarget::kWheelSpeed, "wheel.speed"},
    {SignalTarget::kWheelSteeringAngle, "wheel.steering_angle"},
    {SignalTarget::kWheelLeftTicks, "wheel.left_ticks"},
    {SignalTarget::kWheelRightTicks, "wheel.right_ticks"},
}};

constexpr double kDegree = std::numbers::pi / 180.0;
/// Standard gravity, m/s^2 (the "g" unit of accelerometers).
constexpr double kStandardGravity = 9.80665;

}  // namespace

std::string_view SignalTargetName(SignalTarget target) {
  for (const auto& [value, name] : kTargetNames) {
    if (value == target) return name;
  }
  return "none";
}

std::optional<SignalTarget> ParseSignalTarget(std::string_view name) {
  for (const auto& [value, text] : kTargetNames) {
    if (text == name) return value;
  }
  return std::nullopt;
}

bool IsImuTarget(SignalTarget target) {
  return target >= SignalTarget::kImuAngularVelocityX && target <= SignalTarget::kImuOrientationYaw;
}

bool IsWheelTarget(SignalTarget target) { return target >= SignalTarget::kWheelLeftSpeed; }

bool IsTickTarget(SignalTarget target) {
  return target == SignalTarget::kWheelLeftTicks || target == SignalTarget::kWheelRightTicks;
}

std::optional<double> SiPerUnit(SignalTarget target, std::string_view unit) {
  switch (target) {
    case SignalTarget::kNone:
      return 1.0;
    case SignalTarget::kImuAngularVelocityX:
    case SignalTarget::kImuAngularVelocityY:
    case SignalTarget::kImuAngularVelocityZ:
      if (unit == "rad/s") return 1.0;
      if (unit == "deg/s") return kDegree;
      return std::nullopt;
    case SignalTarget::kImuLinearAccelerationX:
    case SignalTarget::kImuLinearAccelerationY:
    case SignalTarget::kImuLinearAccelerationZ:
      if (unit == "m/s^2" || unit == "m/s2") return 1.0;
      if (unit == "g") return kStandardGravity;
      return std::nullopt;
    case SignalTarget::kImuOrientationRoll:
    case SignalTarget::kImuOrientationPitch:
    case SignalTarget::kImuOrientationYaw:
    case SignalTarget::kWheelSteeringAngle:
      if (unit == "rad") return 1.0;
      if (unit == "deg") return kDegree;
      return std::nullopt;
    case SignalTarget::kWheelLeftSpeed:
    case SignalTarget::kWheelRightSpeed:
    case SignalTarget::kWheelSpeed:
      if (unit == "m/s") return 1.0;
      if (unit == "km/h") return 1.0 / 3.6;
      if (unit == "mm/s") return 1e-3;
      return std::nullopt;
    case SignalTarget::kWheelLeftTicks:
    case SignalTarget::kWheelRightTicks:
      if (unit.empty() || unit == "ticks") return 1.0;
      return std::nullopt;
  }
  return std::nullopt;
}

std::string CanSignal::Validate(std::size_t payload_length) const {
  const std::string where = "signal '" + name + "': ";
  if (name.empty()) return "signal without a name";
  if (length_bits < 1 || length_bits > 64) return where + "length must be 1..64 bits";
  if (!SignalFits(start_bit, length_bits, byte_order, payload_length)) {
    return where + "bits do not fit in the " + std::to_string(payload_length) + "-byte payload";
  }
  if (!std::isfinite(factor) || factor == 0.0) return where + "factor must be finite and non-zero";
  if (!std::isfinite(offset)) return where + "offset must be finite";
  if (!SiPerUnit(target, unit)) {
    return where + "unit '" + unit + "' does not suit target " + std::string(SignalTargetName(target));
  }
  if (IsTickTarget(target) && (factor != 1.0 || offset != 0.0 || is_signed)) {
    return where + "tick counters must be unsigned with factor 1 and offset 0";
  }
  return {};
}

}  // namespace wsdf::can
