#include "drivers/can/can_message_decoder.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/drivers/can/can_test_maps.h"

namespace wsdf::can {
namespace {

using odometry::ImuMeasurement;
using odometry::WheelOdometryMeasurement;

constexpr double kDeg = std::numbers::pi / 180.0;

CanFrame Frame(std::uint32_t id, bool extended, std::initializer_list<std::uint8_t> data,
               double stamp_s = 1.0) {
  CanFrame frame;
  frame.id = id;
  frame.extended = extended;
  frame.length = static_cast<std::uint8_t>(data.size());
  std::copy(data.begin(), data.end(), frame.data.begin());
  frame.stamp = SensorTimeFromSeconds(stamp_s);
  return frame;
}

TEST(CanMessageDecoderTest, DecodesJ1939AngularRateToRadiansPerSecond) {
  CanMessageDecoder decoder(testing::TestMap());
  // x: 0x7D00 -> 0 deg/s; y: 0x7E00 -> +2 deg/s; z: 0x7C80 = 31872 -> -1 deg/s.
  const CanMeasurement result =
      decoder.Decode(Frame(0x0CF02AE2, true, {0x00, 0x7D, 0x00, 0x7E, 0x80, 0x7C, 0x00, 0xFF}, 2.5));
  ASSERT_TRUE(std::holds_alternative<ImuMeasurement>(result));
  const ImuMeasurement& imu = std::get<ImuMeasurement>(result);
  EXPECT_EQ(imu.stamp, SensorTimeFromSeconds(2.5));
  ASSERT_TRUE(imu.angular_velocity_rad_s.has_value());
  EXPECT_NEAR(imu.angular_velocity_rad_s->x(), 0.0, 1e-12);
  EXPECT_NEAR(imu.angular_velocity_rad_s->y(), 2.0 * kDeg, 1e-12);
  EXPECT_NEAR(imu.angular_velocity_rad_s->z(), -1.0 * kDeg, 1e-12);
  EXPECT_FALSE(imu.linear_acceleration_m_s2.has_value());
  EXPECT_EQ(decoder.stats().imu, 1u);
}

TEST(CanMessageDecoderTest, DecodesMotorolaWheelSpeedsAndSteering) {
  CanMessageDecoder decoder(testing::TestMap());
  // Left 0x01F4 = 500 mm/s, right 0xFE0C = -500 mm/s (big-endian, signed).
  const auto wheel =
      std::get<WheelOdometryMeasurement>(decoder.Decode(Frame(0x181, false, {0x01, 0xF4, 0xFE, 0x0C})));
  EXPECT_DOUBLE_EQ(*wheel.left_speed_m_s, 0.5);
  EXPECT_DOUBLE_EQ(*wheel.right_speed_m_s, -0.5);
  EXPECT_FALSE(wheel.steering_angle_rad.has_value());
  // 0xF830 = -2000 -> -20.00 deg (little-endian, signed).
  const auto steering =
      std::get<WheelOdometryMeasurement>(decoder.Decode(Frame(0x185, false, {0x30, 0xF8, 0x00})));
  EXPECT_NEAR(*steering.steering_angle_rad, -20.0 * kDeg, 1e-12);
}

TEST(CanMessageDecoderTest, DecodesTickCountersRaw) {
  CanMessageDecoder decoder(testing::TestMap());
  const auto wheel =
      std::get<WheelOdometryMeasurement>(decoder.Decode(Frame(0x200, false, {0xFF, 0xFE, 0x00, 0x02})));
  EXPECT_EQ(*wheel.left_ticks, 0xFFFEu);
  EXPECT_EQ(*wheel.right_ticks, 2u);
}

TEST(CanMessageDecoderTest, CountsUnknownIdsBadLengthsAndNonDataFrames) {
  CanMessageDecoder decoder(testing::TestMap());
  EXPECT_TRUE(std::holds_alternative<std::monostate>(decoder.Decode(Frame(0x182, false, {0, 0, 0, 0}))));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(decoder.Decode(Frame(0x181, true, {0, 0, 0, 0}))));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(decoder.Decode(Frame(0x181, false, {0, 0, 0}))));
  CanFrame fd = Frame(0x181, false, {0, 0, 0, 0});
  fd.fd = true;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(decoder.Decode(fd)));
  CanFrame remote = Frame(0x181, false, {});
  remote.remote = true;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(decoder.Decode(remote)));
  CanFrame error = Frame(0x40, false, {0, 0, 0, 0, 0, 0, 0, 0});
  error.error = true;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(decoder.Decode(error)));
  EXPECT_EQ(decoder.stats().frames, 6u);
  EXPECT_EQ(decoder.stats().unknown_id, 2u);
  EXPECT_EQ(decoder.stats().bad_length, 1u);
  EXPECT_EQ(decoder.stats().wrong_format, 1u);
  EXPECT_EQ(decoder.stats().remote, 1u);
  EXPECT_EQ(decoder.stats().error_frames, 1u);
}

TEST(CanMessageDecoderTest, ReportsPerMessageTimeouts) {
  CanMessageDecoder decoder(testing::TestMap());
  EXPECT_TRUE(decoder.AnyTimedOut(SensorTimeFromSeconds(0.0)));
  decoder.Decode(Frame(0x181, false, {0, 0, 0, 0}, 10.0));
  const std::vector<CanMessageStatus> soon = decoder.Status(SensorTimeFromSeconds(10.04));
  ASSERT_EQ(soon.size(), 4u);
  EXPECT_EQ(soon[1].name, "rear_wheel_speeds");
  EXPECT_EQ(soon[1].received, 1u);
  EXPECT_FALSE(soon[1].timed_out);
  EXPECT_TRUE(soon[0].timed_out);  // Never received.
  EXPECT_TRUE(decoder.Status(SensorTimeFromSeconds(10.06))[1].timed_out);
}

}  // namespace
}  // namespace wsdf::can
