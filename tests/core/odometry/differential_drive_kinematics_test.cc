#include "core/odometry/differential_drive_kinematics.h"

#include <gtest/gtest.h>

namespace wsdf::odometry {
namespace {

TEST(DifferentialDriveKinematicsTest, EqualWheelSpeedsDriveStraight) {
  const DifferentialDriveKinematics kinematics(DifferentialDriveOptions{.track_width_m = 0.5});
  const BodyVelocity v = kinematics.FromWheelSpeeds(1.2, 1.2);
  EXPECT_DOUBLE_EQ(v.linear_m_s, 1.2);
  EXPECT_DOUBLE_EQ(v.yaw_rate_rad_s, 0.0);
}

TEST(DifferentialDriveKinematicsTest, FasterRightWheelTurnsLeft) {
  const DifferentialDriveKinematics kinematics(DifferentialDriveOptions{.track_width_m = 0.5});
  // (1.0 - 0.5) / 0.5 = 1 rad/s counter-clockwise; forward speed is the mean, 0.75 m/s.
  const BodyVelocity v = kinematics.FromWheelSpeeds(0.5, 1.0);
  EXPECT_DOUBLE_EQ(v.linear_m_s, 0.75);
  EXPECT_DOUBLE_EQ(v.yaw_rate_rad_s, 1.0);
}

TEST(DifferentialDriveKinematicsTest, ToWheelSpeedsInvertsFromWheelSpeeds) {
  const DifferentialDriveKinematics kinematics(DifferentialDriveOptions{.track_width_m = 0.42});
  double left = 0.0, right = 0.0;
  kinematics.ToWheelSpeeds(BodyVelocity{.linear_m_s = 0.3, .yaw_rate_rad_s = -0.8}, &left, &right);
  const BodyVelocity v = kinematics.FromWheelSpeeds(left, right);
  EXPECT_NEAR(v.linear_m_s, 0.3, 1e-12);
  EXPECT_NEAR(v.yaw_rate_rad_s, -0.8, 1e-12);
}

TEST(DifferentialDriveKinematicsTest, ValidateRejectsNonPositiveTrack) {
  EXPECT_TRUE(DifferentialDriveOptions{}.Validate().empty());
  EXPECT_FALSE(DifferentialDriveOptions{.track_width_m = -0.1}.Validate().empty());
}

}  // namespace
}  // namespace wsdf::odometry
