#include "core/odometry/wheel_odometry_model.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::odometry {
namespace {

SensorTime At(double seconds) { return SensorTimeFromSeconds(seconds); }

WheelOdometryModelOptions Ackermann() { return WheelOdometryModelOptions{}; }

WheelOdometryModelOptions DifferentialDrive() {
  WheelOdometryModelOptions options;
  options.kinematics = WheelKinematics::kDifferentialDrive;
  options.differential_drive.track_width_m = 0.5;
  options.ticks = WheelTickCounterOptions{.counter_bits = 16, .ticks_per_m = 1000.0};
  return options;
}

TEST(WheelOdometryModelTest, AckermannCombinesSpeedWithEarlierSteeringMessage) {
  WheelOdometryModel model(Ackermann());
  EXPECT_FALSE(model.Update({.stamp = At(1.0), .steering_angle_rad = std::numbers::pi / 4.0}).has_value());
  const auto v = model.Update({.stamp = At(1.01), .left_speed_m_s = 0.8, .right_speed_m_s = 1.0});
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(v->linear_m_s, 0.9, 1e-12);      // Mean of the rear wheels.
  EXPECT_NEAR(v->yaw_rate_rad_s, 1.0, 1e-12);  // 0.9 * tan(45 deg) / 0.9.
  EXPECT_EQ(model.stats().incomplete, 0u);
}

TEST(WheelOdometryModelTest, AckermannPrefersAxleSpeedOverWheelSpeeds) {
  WheelOdometryModel model(Ackermann());
  const auto v = model.Update({.stamp = At(1.0),
                               .left_speed_m_s = 5.0,
                               .right_speed_m_s = 5.0,
                               .speed_m_s = 1.0,
                               .steering_angle_rad = 0.0});
  ASSERT_TRUE(v.has_value());
  EXPECT_DOUBLE_EQ(v->linear_m_s, 1.0);
}

TEST(WheelOdometryModelTest, AckermannDropsSpeedWithoutFreshSteering) {
  WheelOdometryModel model(Ackermann());
  EXPECT_FALSE(model.Update({.stamp = At(1.0), .speed_m_s = 1.0}).has_value());
  model.Update({.stamp = At(1.0), .steering_angle_rad = 0.1});
  EXPECT_FALSE(model.Update({.stamp = At(2.0), .speed_m_s = 1.0}).has_value());
  EXPECT_EQ(model.stats().stale_steering, 2u);
}

TEST(WheelOdometryModelTest, RejectsImplausibleSteeringAndNonFiniteValues) {
  WheelOdometryModel model(Ackermann());
  EXPECT_FALSE(model.Update({.stamp = At(1.0), .speed_m_s = 1.0, .steering_angle_rad = 1.2}).has_value());
  EXPECT_FALSE(
      model.Update({.stamp = At(1.0), .speed_m_s = std::nan(""), .steering_angle_rad = 0.0}).has_value());
  EXPECT_EQ(model.stats().bad_steering, 1u);
  EXPECT_EQ(model.stats().non_finite, 1u);
}

TEST(WheelOdometryModelTest, DifferentialDriveFromWheelSpeeds) {
  WheelOdometryModel model(DifferentialDrive());
  const auto v = model.Update({.stamp = At(1.0), .left_speed_m_s = 0.5, .right_speed_m_s = 1.0});
  ASSERT_TRUE(v.has_value());
  EXPECT_DOUBLE_EQ(v->linear_m_s, 0.75);
  EXPECT_DOUBLE_EQ(v->yaw_rate_rad_s, 1.0);
  EXPECT_FALSE(model.Update({.stamp = At(1.1), .left_speed_m_s = 0.5}).has_value());
  EXPECT_EQ(model.stats().incomplete, 1u);
}

TEST(WheelOdometryModelTest, DifferentialDriveFromWrappingTicks) {
  WheelOdometryModel model(DifferentialDrive());
  EXPECT_FALSE(model.Update({.stamp = At(1.0), .left_ticks = 65500, .right_ticks = 65500}).has_value());
  // 0.1 s later: left +100 ticks (0.1 m, wrapped), right +136 ticks: 1.0 and 1.36 m/s.
  const auto v = model.Update({.stamp = At(1.1), .left_ticks = 64, .right_ticks = 100});
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(v->linear_m_s, 1.18, 1e-9);
  EXPECT_NEAR(v->yaw_rate_rad_s, (1.36 - 1.0) / 0.5, 1e-9);
}

TEST(WheelOdometryModelTest, TickGapRestartsCounting) {
  WheelOdometryModel model(DifferentialDrive());
  model.Update({.stamp = At(1.0), .left_ticks = 0, .right_ticks = 0});
  EXPECT_FALSE(model.Update({.stamp = At(3.0), .left_ticks = 100, .right_ticks = 100}).has_value());
  EXPECT_EQ(model.stats().tick_gaps, 2u);  // One per counter.
  EXPECT_TRUE(model.Update({.stamp = At(3.1), .left_ticks = 200, .right_ticks = 200}).has_value());
}

TEST(WheelOdometryModelTest, RejectsTicksBeyondTheCounterWidth) {
  WheelOdometryModel model(DifferentialDrive());
  model.Update({.stamp = At(1.0), .left_ticks = 10, .right_ticks = 10});
  EXPECT_FALSE(model.Update({.stamp = At(1.1), .left_ticks = 70000, .right_ticks = 20}).has_value());
  EXPECT_EQ(model.stats().tick_out_of_range, 1u);
}

TEST(WheelOdometryModelTest, MessageWithNothingUsableIsIncomplete) {
  WheelOdometryModel model(Ackermann());
  EXPECT_FALSE(model.Update({.stamp = At(1.0)}).has_value());
  EXPECT_EQ(model.stats().incomplete, 1u);
}

TEST(WheelOdometryModelTest, ValidateChecksTheSelectedKinematics) {
  WheelOdometryModelOptions options = DifferentialDrive();
  options.differential_drive.track_width_m = 0.0;
  EXPECT_FALSE(options.Validate().empty());
  options.kinematics = WheelKinematics::kAckermann;
  EXPECT_TRUE(options.Validate().empty());
  options.steering_timeout_s = 0.0;
  EXPECT_FALSE(options.Validate().empty());
}

}  // namespace
}  // namespace wsdf::odometry
