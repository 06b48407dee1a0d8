#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace wsdf::can {

/// Bit order of a signal, with DBC semantics (`@1` Intel, `@0` Motorola).
enum class ByteOrder {
  kLittleEndian,  ///< Intel: start bit is the LSB; bits continue upward through the bytes.
  kBigEndian,     ///< Motorola: start bit is the MSB in DBC sawtooth numbering (bit 7 of byte 0 = 7).
};

/// The measurement field a signal fills. Values are converted from the signal's unit to SI.
enum class SignalTarget {
  kNone,                    ///< Decoded but not used (status, counters, figures of merit).
  kImuAngularVelocityX,     ///< imu.angular_velocity.x, rad/s (unit rad/s or deg/s).
  kImuAngularVelocityY,     ///< imu.angular_velocity.y
  kImuAngularVelocityZ,     ///< imu.angular_velocity.z
  kImuLinearAccelerationX,  ///< imu.linear_acceleration.x, m/s^2 (unit m/s^2, m/s2 or g).
  kImuLinearAccelerationY,  ///< imu.linear_acceleration.y
  kImuLinearAccelerationZ,  ///< imu.linear_acceleration.z
  kImuOrientationRoll,      ///< imu.orientation.roll, rad (unit rad or deg).
  kImuOrientationPitch,     ///< imu.orientation.pitch
  kImuOrientationYaw,       ///< imu.orientation.yaw
  kWheelLeftSpeed,          ///< wheel.left_speed, m/s (unit m/s, km/h or mm/s).
  kWheelRightSpeed,         ///< wheel.right_speed
  kWheelSpeed,              ///< wheel.speed (rear axle centre)
  kWheelSteeringAngle,      ///< wheel.steering_angle, rad (unit rad or deg).
  kWheelLeftTicks,          ///< wheel.left_ticks, raw counter (unit ticks or empty); factor 1, offset 0.
  kWheelRightTicks,         ///< wheel.right_ticks
};

/// The YAML/config name of a target ("imu.angular_velocity.z", "none", ...).
std::string_view SignalTargetName(SignalTarget target);
/// Inverse of SignalTargetName; nullopt for an unknown name.
std::optional<SignalTarget> ParseSignalTarget(std::string_view name);
/// True for imu.* targets.
bool IsImuTarget(SignalTarget target);
/// True for wheel.* targets.
bool IsWheelTarget(SignalTarget target);
/// True for tick-counter targets (raw integers that wrap instead of saturating when encoded).
bool IsTickTarget(SignalTarget target);
/// SI value per unit of `unit` for `target` (e.g. deg/s → pi/180); nullopt when the unit does not fit.
std::optional<double> SiPerUnit(SignalTarget target, std::string_view unit);

/// One signal of a CAN message: the DBC `SG_` tuple plus the field it fills.
/// Physical value (in `unit`) = raw * factor + offset.
struct CanSignal {
  /// Signal name (for messages and diagnostics).
  std::string name{};
  /// DBC start bit (0..511): LSB for little-endian, MSB (sawtooth numbering) for big-endian.
  unsigned start_bit = 0;
  /// Length in bits (1..64).
  unsigned length_bits = 1;
  /// Bit order, as DBC @1 / @0.
  ByteOrder byte_order = ByteOrder::kLittleEndian;
  /// Two's complement (DBC `-`) instead of unsigned (`+`).
  bool is_signed = false;
  /// Physical units per raw count; non-zero.
  double factor = 1.0;
  /// Physical value at raw 0, in `unit`.
  double offset = 0.0;
  /// Unit of the physical value; must suit the target (see SignalTarget).
  std::string unit{};
  /// Field this signal fills.
  SignalTarget target = SignalTarget::kNone;

  /// Empty when valid for a payload of `payload_length` bytes, otherwise what is wrong.
  std::string Validate(std::size_t payload_length) const;
};

}  // namespace wsdf::can
