#include "core/odometry/odometry_integrator.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::odometry {
namespace {

SensorTime At(double seconds) { return SensorTimeFromSeconds(seconds); }

ImuMeasurement YawRate(double seconds, double yaw_rate_rad_s) {
  ImuMeasurement imu;
  imu.stamp = At(seconds);
  imu.angular_velocity_rad_s = Eigen::Vector3d(0.0, 0.0, yaw_rate_rad_s);
  return imu;
}

TEST(OdometryIntegratorTest, StraightLineAtConstantSpeed) {
  OdometryIntegrator integrator(OdometryIntegratorOptions{});
  for (int i = 0; i <= 10; ++i) integrator.AddWheelVelocity(At(0.1 * i), BodyVelocity{.linear_m_s = 2.0});
  EXPECT_NEAR(integrator.PoseAt(At(1.0))->x(), 2.0, 1e-9);
  EXPECT_NEAR(integrator.PoseAt(At(0.55))->x(), 1.1, 1e-9);
  EXPECT_NEAR(integrator.PoseAt(At(1.0))->y(), 0.0, 1e-12);
}

TEST(OdometryIntegratorTest, ConstantTurnFollowsTheCircleExactly) {
  OdometryIntegrator integrator(OdometryIntegratorOptions{});
  const double radius_m = 2.0, speed_m_s = 1.0;
  // Quarter circle: pi/2 * 2 m at 1 m/s = pi s, in 10 steps.
  const double duration_s = std::numbers::pi;
  for (int i = 0; i <= 10; ++i) {
    integrator.AddWheelVelocity(At(duration_s * i / 10.0), BodyVelocity{speed_m_s, speed_m_s / radius_m});
  }
  const Pose2D end = *integrator.PoseAt(At(duration_s));
  EXPECT_NEAR(end.x(), radius_m, 1e-9);
  EXPECT_NEAR(end.y(), radius_m, 1e-9);
  EXPECT_NEAR(end.yaw(), std::numbers::pi / 2.0, 1e-9);
}

TEST(OdometryIntegratorTest, FreshImuYawRateReplacesWheelYawRate) {
  OdometryIntegrator integrator(OdometryIntegratorOptions{});
  integrator.AddWheelVelocity(At(0.0), BodyVelocity{0.0, 0.3});
  integrator.AddImu(YawRate(0.05, 0.5));
  integrator.AddWheelVelocity(At(0.1), BodyVelocity{0.0, 0.3});
  EXPECT_NEAR(integrator.Latest()->pose.yaw(), 0.05, 1e-12);
  EXPECT_EQ(integrator.stats().imu_fused_steps, 1u);
}

TEST(OdometryIntegratorTest, ImuWeightBlendsYawRates) {
  OdometryIntegratorOptions options;
  options.imu_yaw_rate_weight = 0.25;
  OdometryIntegrator integrator(options);
  integrator.AddWheelVelocity(At(0.0), BodyVelocity{0.0, 0.2});
  integrator.AddImu(YawRate(0.1, 1.0));
  integrator.AddWheelVelocity(At(0.2), BodyVelocity{0.0, 0.2});
  EXPECT_NEAR(integrator.Latest()->pose.yaw(), 0.2 * (0.25 * 1.0 + 0.75 * 0.2), 1e-12);
}

TEST(OdometryIntegratorTest, StaleImuFallsBackToWheels) {
  OdometryIntegratorOptions options;
  options.imu_timeout_s = 0.1;
  OdometryIntegrator integrator(options);
  integrator.AddImu(YawRate(0.0, 1.0));
  integrator.AddWheelVelocity(At(0.5), BodyVelocity{0.0, 0.2});
  integrator.AddWheelVelocity(At(0.6), BodyVelocity{0.0, 0.2});
  EXPECT_NEAR(integrator.Latest()->pose.yaw(), 0.02, 1e-12);
  EXPECT_EQ(integrator.stats().wheel_only_steps, 1u);
}

TEST(OdometryIntegratorTest, RejectsAndCountsOutOfOrderAndStaleInputs) {
  OdometryIntegrator integrator(OdometryIntegratorOptions{});
  EXPECT_TRUE(integrator.AddWheelVelocity(At(1.0), BodyVelocity{1.0, 0.0}));
  EXPECT_FALSE(integrator.AddWheelVelocity(At(1.0), BodyVelocity{1.0, 0.0}));
  EXPECT_FALSE(integrator.AddWheelVelocity(At(0.5), BodyVelocity{1.0, 0.0}));
  EXPECT_FALSE(integrator.AddImu(YawRate(0.9, 0.1)));  // Older than the last integrated step.
  EXPECT_TRUE(integrator.AddImu(YawRate(1.05, 0.1)));
  EXPECT_FALSE(integrator.AddImu(YawRate(1.04, 0.1)));
  ImuMeasurement no_gyro;
  no_gyro.stamp = At(1.06);
  EXPECT_FALSE(integrator.AddImu(no_gyro));
  EXPECT_FALSE(integrator.AddWheelVelocity(At(2.0), BodyVelocity{std::nan(""), 0.0}));
  EXPECT_EQ(integrator.stats().out_of_order_wheel, 2u);
  EXPECT_EQ(integrator.stats().stale_imu, 2u);
  EXPECT_EQ(integrator.stats().imu_without_yaw_rate, 1u);
  EXPECT_EQ(integrator.stats().non_finite, 1u);
}

TEST(OdometryIntegratorTest, GapIntegratesNoMotion) {
  OdometryIntegrator integrator(OdometryIntegratorOptions{});
  integrator.AddWheelVelocity(At(0.0), BodyVelocity{1.0, 0.0});
  integrator.AddWheelVelocity(At(5.0), BodyVelocity{1.0, 0.0});
  EXPECT_NEAR(integrator.Latest()->pose.x(), 0.0, 1e-12);
  EXPECT_EQ(integrator.stats().gaps, 1u);
}

TEST(OdometryIntegratorTest, IncrementIsRelativeMotionInTheEarlierFrame) {
  OdometryIntegrator integrator(OdometryIntegratorOptions{});
  // Turn in place by 90 degrees over 1 s, then (after a blended step) drive 1 m straight ahead.
  for (int i = 0; i <= 10; ++i)
    integrator.AddWheelVelocity(At(0.1 * i), BodyVelocity{0.0, std::numbers::pi / 2});
  integrator.AddWheelVelocity(At(1.1), BodyVelocity{1.0, 0.0});
  for (int i = 12; i <= 21; ++i) integrator.AddWheelVelocity(At(0.1 * i), BodyVelocity{1.0, 0.0});
  const Pose2D increment = *integrator.Increment(At(1.1), At(2.1));
  EXPECT_NEAR(increment.x(), 1.0, 1e-9);
  EXPECT_NEAR(increment.y(), 0.0, 1e-9);
  EXPECT_NEAR(integrator.PoseAt(At(1.0))->yaw(), std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(integrator.Increment(At(0.0), At(1.0))->yaw(), std::numbers::pi / 2, 1e-9);
  EXPECT_FALSE(integrator.Increment(At(1.0), At(3.0)).has_value());
}

TEST(OdometryIntegratorTest, ValidateRejectsBadOptions) {
  EXPECT_TRUE(OdometryIntegratorOptions{}.Validate().empty());
  OdometryIntegratorOptions options;
  options.imu_yaw_rate_weight = 1.5;
  EXPECT_FALSE(options.Validate().empty());
  options = OdometryIntegratorOptions{};
  options.buffer_capacity = 1;
  EXPECT_FALSE(options.Validate().empty());
}

}  // namespace
}  // namespace wsdf::odometry
