#include "core/odometry/ackermann_kinematics.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::odometry {
namespace {

TEST(AckermannKinematicsTest, DefaultWheelbaseIsThePapersRobot) {
  EXPECT_EQ(AckermannOptions{}.wheelbase_m, 0.9);
}

TEST(AckermannKinematicsTest, StraightAheadHasNoYawRate) {
  const AckermannKinematics kinematics(AckermannOptions{});
  const BodyVelocity v = kinematics.FromSpeedAndSteering(2.0, 0.0);
  EXPECT_DOUBLE_EQ(v.linear_m_s, 2.0);
  EXPECT_DOUBLE_EQ(v.yaw_rate_rad_s, 0.0);
}

TEST(AckermannKinematicsTest, YawRateIsSpeedTimesTanSteeringOverWheelbase) {
  const AckermannKinematics kinematics(AckermannOptions{});
  // tan(pi/4) = 1: yaw rate = 0.9 m/s / 0.9 m = 1 rad/s (turning circle radius = wheelbase).
  const BodyVelocity v = kinematics.FromSpeedAndSteering(0.9, std::numbers::pi / 4.0);
  EXPECT_NEAR(v.yaw_rate_rad_s, 1.0, 1e-12);
  const BodyVelocity right = kinematics.FromSpeedAndSteering(0.9, -std::numbers::pi / 4.0);
  EXPECT_NEAR(right.yaw_rate_rad_s, -1.0, 1e-12);
}

TEST(AckermannKinematicsTest, ReversingTurnsTheOtherWay) {
  const AckermannKinematics kinematics(AckermannOptions{});
  EXPECT_LT(kinematics.FromSpeedAndSteering(-1.0, 0.3).yaw_rate_rad_s, 0.0);
}

TEST(AckermannKinematicsTest, SteeringAngleForInvertsFromSpeedAndSteering) {
  const AckermannKinematics kinematics(AckermannOptions{});
  const double steering = kinematics.SteeringAngleFor(1.5, 0.7);
  EXPECT_NEAR(kinematics.FromSpeedAndSteering(1.5, steering).yaw_rate_rad_s, 0.7, 1e-12);
  EXPECT_EQ(kinematics.SteeringAngleFor(0.0, 0.7), 0.0);
}

TEST(AckermannKinematicsTest, RejectsImplausibleSteeringAngles) {
  const AckermannKinematics kinematics(AckermannOptions{.wheelbase_m = 0.9, .max_steering_angle_rad = 0.6});
  EXPECT_TRUE(kinematics.IsPlausibleSteeringAngle(-0.6));
  EXPECT_FALSE(kinematics.IsPlausibleSteeringAngle(0.61));
  EXPECT_FALSE(kinematics.IsPlausibleSteeringAngle(std::nan("")));
}

TEST(AckermannKinematicsTest, ValidateRejectsBadOptions) {
  EXPECT_TRUE(AckermannOptions{}.Validate().empty());
  EXPECT_FALSE((AckermannOptions{.wheelbase_m = 0.0}).Validate().empty());
  EXPECT_FALSE((AckermannOptions{.wheelbase_m = 0.9, .max_steering_angle_rad = 2.0}).Validate().empty());
}

}  // namespace
}  // namespace wsdf::odometry
