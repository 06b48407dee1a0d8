#include "drivers/can/can_signal.h"

#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::can {
namespace {

CanSignal Valid() {
  CanSignal signal;
  signal.name = "yaw_rate";
  signal.start_bit = 32;
  signal.length_bits = 16;
  signal.factor = 1.0 / 128.0;
  signal.offset = -250.0;
  signal.unit = "deg/s";
  signal.target = SignalTarget::kImuAngularVelocityZ;
  return signal;
}

TEST(CanSignalTest, TargetNamesRoundTrip) {
  for (const char* name :
       {"none", "imu.angular_velocity.z", "imu.linear_acceleration.x", "imu.orientation.yaw", "wheel.speed",
        "wheel.steering_angle", "wheel.left_ticks"}) {
    const std::optional<SignalTarget> target = ParseSignalTarget(name);
    ASSERT_TRUE(target.has_value()) << name;
    EXPECT_EQ(SignalTargetName(*target), name);
  }
  EXPECT_FALSE(ParseSignalTarget("imu.angular_velocity.w").has_value());
}

TEST(CanSignalTest, UnitsConvertToSi) {
  EXPECT_DOUBLE_EQ(*SiPerUnit(SignalTarget::kImuAngularVelocityZ, "deg/s"), std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(*SiPerUnit(SignalTarget::kWheelSpeed, "km/h"), 1.0 / 3.6);
  EXPECT_DOUBLE_EQ(*SiPerUnit(SignalTarget::kImuLinearAccelerationZ, "g"), 9.80665);
  EXPECT_FALSE(SiPerUnit(SignalTarget::kWheelSpeed, "deg").has_value());
  EXPECT_FALSE(SiPerUnit(SignalTarget::kWheelLeftTicks, "m").has_value());
  EXPECT_TRUE(SiPerUnit(SignalTarget::kNone, "anything").has_value());
}

TEST(CanSignalTest, ValidateAcceptsAGoodSignal) { EXPECT_EQ(Valid().Validate(8), ""); }

TEST(CanSignalTest, ValidateRejectsEachBadField) {
  CanSignal signal = Valid();
  EXPECT_NE(signal.Validate(5), "");  // Bits 32..47 do not fit 5 bytes.
  signal = Valid();
  signal.name.clear();
  EXPECT_NE(signal.Validate(8), "");
  signal = Valid();
  signal.length_bits = 0;
  EXPECT_NE(signal.Validate(8), "");
  signal = Valid();
  signal.factor = 0.0;
  EXPECT_NE(signal.Validate(8), "");
  signal = Valid();
  signal.unit = "m/s";
  EXPECT_NE(signal.Validate(8), "");
  signal = Valid();
  signal.target = SignalTarget::kWheelLeftTicks;
  signal.unit = "ticks";
  EXPECT_NE(signal.Validate(8), "");  // Ticks need factor 1 and offset 0.
}

}  // namespace
}  // namespace wsdf::can
