#include "drivers/can/can_message_encoder.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/can/can_message_decoder.h"
#include "tests/drivers/can/can_test_maps.h"

namespace wsdf::can {
namespace {

using odometry::ImuMeasurement;
using odometry::WheelOdometryMeasurement;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(CanMessageEncoderTest, EncodesAngularRateAsJ1939Bytes) {
  const CanMessageEncoder encoder(testing::TestMap());
  ImuMeasurement imu;
  imu.stamp = SensorTimeFromSeconds(3.0);
  imu.angular_velocity_rad_s = Eigen::Vector3d(0.0, 2.0 * kDeg, -1.0 * kDeg);
  std::string error;
  const std::optional<CanFrame> frame = encoder.Encode("imu_angular_rate", imu, &error);
  ASSERT_TRUE(frame.has_value()) << error;
  EXPECT_EQ(frame->id, 0x0CF02AE2u);
  EXPECT_TRUE(frame->extended);
  EXPECT_EQ(frame->stamp, imu.stamp);
  const std::array<std::uint8_t, 8> expected{0x00, 0x7D, 0x00, 0x7E, 0x80, 0x7C, 0x00, 0x00};
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), frame->data.begin()));
  EXPECT_EQ(frame->length, 8);
}

TEST(CanMessageEncoderTest, EncodesMotorolaSignedWheelSpeeds) {
  const CanMessageEncoder encoder(testing::TestMap());
  WheelOdometryMeasurement wheel;
  wheel.left_speed_m_s = 0.5;
  wheel.right_speed_m_s = -0.5;
  std::string error;
  const CanFrame frame = *encoder.Encode("rear_wheel_speeds", wheel, &error);
  EXPECT_EQ(frame.data[0], 0x01);
  EXPECT_EQ(frame.data[1], 0xF4);
  EXPECT_EQ(frame.data[2], 0xFE);
  EXPECT_EQ(frame.data[3], 0x0C);
}

TEST(CanMessageEncoderTest, TickCountersWrapModuloTheirWidth) {
  const CanMessageEncoder encoder(testing::TestMap());
  WheelOdometryMeasurement wheel;
  wheel.left_ticks = 65536 + 5;
  wheel.right_ticks = 65535;
  std::string error;
  const CanFrame frame = *encoder.Encode("wheel_ticks", wheel, &error);
  EXPECT_EQ(frame.data[0], 0x00);
  EXPECT_EQ(frame.data[1], 0x05);
  EXPECT_EQ(frame.data[2], 0xFF);
  EXPECT_EQ(frame.data[3], 0xFF);
}

TEST(CanMessageEncoderTest, OutOfRangeIsRejectedOrSaturatedByPolicy) {
  ImuMeasurement imu;
  imu.angular_velocity_rad_s = Eigen::Vector3d(0.0, -300.0 * kDeg, 407.0 * kDeg);
  std::string error;
  EXPECT_FALSE(CanMessageEncoder(testing::TestMap()).Encode("imu_angular_rate", imu, &error).has_value());
  EXPECT_NE(error.find("rate_y"), std::string::npos) << error;
  const CanMessageEncoder saturating(testing::TestMap(), OutOfRangePolicy::kSaturate);
  std::vector<std::string> saturated;
  const std::optional<CanFrame> frame = saturating.Encode("imu_angular_rate", imu, &error, &saturated);
  ASSERT_TRUE(frame.has_value()) << error;
  EXPECT_EQ(saturated, (std::vector<std::string>{"rate_y", "rate_z"}));
  EXPECT_EQ(frame->data[2], 0x00);  // rate_y at the bottom of the range (raw 0 = -250 deg/s).
  EXPECT_EQ(frame->data[3], 0x00);
  EXPECT_EQ(frame->data[4], 0xFF);  // rate_z at the top (raw 0xFFFF = 261.99 deg/s).
  EXPECT_EQ(frame->data[5], 0xFF);
  imu.angular_velocity_rad_s = Eigen::Vector3d(0.0, 0.0, std::nan(""));
  EXPECT_FALSE(saturating.Encode("imu_angular_rate", imu, &error, &saturated).has_value());
}

TEST(CanMessageEncoderTest, DecoderInvertsEncoder) {
  const CanMessageEncoder encoder(testing::TestMap());
  CanMessageDecoder decoder(testing::TestMap());
  WheelOdometryMeasurement wheel;
  wheel.steering_angle_rad = 12.34 * kDeg;
  std::string error;
  const auto decoded =
      std::get<WheelOdometryMeasurement>(decoder.Decode(*encoder.Encode("steering_angle", wheel, &error)));
  EXPECT_NEAR(*decoded.steering_angle_rad, 12.34 * kDeg, 0.005 * kDeg);
}

TEST(CanMessageEncoderTest, ReportsMissingFieldsUnknownMessagesAndOverflow) {
  const CanMessageEncoder encoder(testing::TestMap());
  std::string error;
  ImuMeasurement imu;
  EXPECT_FALSE(encoder.Encode("imu_angular_rate", imu, &error).has_value());
  EXPECT_NE(error.find("has no imu.angular_velocity.x"), std::string::npos) << error;
  EXPECT_FALSE(encoder.Encode("no_such_message", imu, &error).has_value());
  EXPECT_NE(error.find("no message named"), std::string::npos);
  EXPECT_FALSE(encoder.Encode("rear_wheel_speeds", imu, &error).has_value());
  EXPECT_NE(error.find("not an IMU message"), std::string::npos);
  imu.angular_velocity_rad_s = Eigen::Vector3d(0.0, 0.0, 300.0 * kDeg);  // Beyond +262 deg/s.
  EXPECT_FALSE(encoder.Encode("imu_angular_rate", imu, &error).has_value());
  EXPECT_NE(error.find("does not fit"), std::string::npos) << error;
  WheelOdometryMeasurement wheel;
  EXPECT_FALSE(encoder.Encode("wheel_ticks", wheel, &error).has_value());
  EXPECT_NE(error.find("has no wheel.left_ticks"), std::string::npos) << error;
}

}  // namespace
}  // namespace wsdf::can
