#pragma once

#include <string>

#include "drivers/can/can_message_map.h"

namespace wsdf::can::testing {

/// A signal for test maps.
inline CanSignal TestSignal(std::string name, unsigned start_bit, unsigned length_bits, ByteOrder order,
                            bool is_signed, double factor, double offset, std::string unit,
                            SignalTarget target) {
  CanSignal signal;
  signal.name = std::move(name);
  signal.start_bit = start_bit;
  signal.length_bits = length_bits;
  signal.byte_order = order;
  signal.is_signed = is_signed;
  signal.factor = factor;
  signal.offset = offset;
  signal.unit = std::move(unit);
  signal.target = target;
  return signal;
}

/// J1939 angular rate (0x0CF02AE2), Motorola rear wheel speeds in mm/s (0x181), steering in 0.01 deg
/// (0x185) and 16-bit big-endian tick counters (0x200): the layouts of config/can/*.yaml.
inline CanMessageMap TestMap() {
  constexpr ByteOrder kIntel = ByteOrder::kLittleEndian;
  constexpr ByteOrder kMotorola = ByteOrder::kBigEndian;
  CanMessageMap map;
  CanMessageSpec rate{
      .name = "imu_angular_rate", .id = 0x0CF02AE2, .extended = true, .length = 8, .timeout_s = 0.05};
  rate.signals = {TestSignal("rate_x", 0, 16, kIntel, false, 1.0 / 128, -250.0, "deg/s",
                             SignalTarget::kImuAngularVelocityX),
                  TestSignal("rate_y", 16, 16, kIntel, false, 1.0 / 128, -250.0, "deg/s",
                             SignalTarget::kImuAngularVelocityY),
                  TestSignal("rate_z", 32, 16, kIntel, false, 1.0 / 128, -250.0, "deg/s",
                             SignalTarget::kImuAngularVelocityZ),
                  TestSignal("fom", 48, 8, kIntel, false, 1.0, 0.0, "", SignalTarget::kNone)};
  CanMessageSpec speeds{.name = "rear_wheel_speeds", .id = 0x181, .length = 4, .timeout_s = 0.05};
  speeds.signals = {
      TestSignal("left", 7, 16, kMotorola, true, 1.0, 0.0, "mm/s", SignalTarget::kWheelLeftSpeed),
      TestSignal("right", 23, 16, kMotorola, true, 1.0, 0.0, "mm/s", SignalTarget::kWheelRightSpeed)};
  CanMessageSpec steering{.name = "steering_angle", .id = 0x185, .length = 3, .timeout_s = 0.1};
  steering.signals = {
      TestSignal("angle", 0, 16, kIntel, true, 0.01, 0.0, "deg", SignalTarget::kWheelSteeringAngle)};
  CanMessageSpec ticks{.name = "wheel_ticks", .id = 0x200, .length = 4, .timeout_s = 0.1};
  ticks.signals = {
      TestSignal("left", 7, 16, kMotorola, false, 1.0, 0.0, "ticks", SignalTarget::kWheelLeftTicks),
      TestSignal("right", 23, 16, kMotorola, false, 1.0, 0.0, "ticks", SignalTarget::kWheelRightTicks)};
  map.messages = {rate, speeds, steering, ticks};
  return map;
}

}  // namespace wsdf::can::testing
