#include "tools/synth/carmen_motion_profile.h"

#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::synth {
namespace {

const SensorTime kT0 = SensorTimeFromSeconds(100.0);
SensorTime At(double s) { return kT0 + SensorDuration(std::llround(s * 1e9)); }

TEST(CarmenMotionProfileTest, ArcsPassThroughTheLoggedPoses) {
  // A quarter circle of radius 2 m in 1 s, then 1 m straight on in 0.5 s.
  const std::vector<StampedOdometry> poses = {{At(0.0), Pose2D(1.0, 1.0, 0.0)},
                                              {At(1.0), Pose2D(3.0, 3.0, std::numbers::pi / 2)},
                                              {At(1.5), Pose2D(3.0, 4.0, std::numbers::pi / 2)}};
  const CarmenMotionProfile profile(poses);
  EXPECT_NEAR(profile.VelocityAt(At(0.5)).linear_m_s, std::numbers::pi, 1e-9);
  EXPECT_NEAR(profile.VelocityAt(At(0.5)).yaw_rate_rad_s, std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(profile.VelocityAt(At(1.2)).linear_m_s, 2.0, 1e-9);
  for (const StampedOdometry& p : poses) {
    EXPECT_NEAR((profile.PoseAt(p.stamp).translation() - p.T_odom_base.translation()).norm(), 0.0, 1e-9);
    EXPECT_NEAR(NormalizeAngle(profile.PoseAt(p.stamp).yaw() - p.T_odom_base.yaw()), 0.0, 1e-9);
  }
  EXPECT_NEAR(profile.DistanceAt(At(1.5)), std::numbers::pi + 1.0, 1e-9);
  EXPECT_NEAR(profile.YawTravelAt(At(1.5)), std::numbers::pi / 2, 1e-9);
  EXPECT_EQ(profile.start(), At(0.0));
  EXPECT_EQ(profile.end(), At(1.5));
}

TEST(CarmenMotionProfileTest, ReversingGivesANegativeSpeed) {
  const CarmenMotionProfile profile({{At(0.0), Pose2D(0.0, 0.0, 0.0)}, {At(2.0), Pose2D(-1.0, 0.0, 0.0)}});
  EXPECT_NEAR(profile.VelocityAt(At(1.0)).linear_m_s, -0.5, 1e-12);
}

TEST(CarmenMotionProfileTest, StandsStillOutsideTheLog) {
  const CarmenMotionProfile profile({{At(0.0), Pose2D(0.0, 0.0, 0.0)}, {At(1.0), Pose2D(1.0, 0.0, 0.0)}});
  EXPECT_EQ(profile.VelocityAt(At(-1.0)).linear_m_s, 0.0);
  EXPECT_EQ(profile.VelocityAt(At(2.0)).linear_m_s, 0.0);
  EXPECT_NEAR(profile.PoseAt(At(5.0)).x(), 1.0, 1e-12);
}

TEST(CarmenMotionProfileTest, NonIncreasingStampsAreSkippedAndCounted) {
  const CarmenMotionProfile profile(
      {{At(0.0), Pose2D(0.0, 0.0, 0.0)}, {At(0.0), Pose2D(5.0, 0.0, 0.0)}, {At(1.0), Pose2D(6.0, 0.0, 0.0)}});
  EXPECT_EQ(profile.skipped_intervals(), 1u);
  EXPECT_NEAR(profile.VelocityAt(At(0.5)).linear_m_s, 1.0, 1e-12);
}

TEST(CarmenMotionProfileTest, FewerThanTwoPosesIsEmpty) {
  EXPECT_TRUE(CarmenMotionProfile({}).empty());
  EXPECT_TRUE(CarmenMotionProfile({{At(0.0), Pose2D()}}).empty());
  EXPECT_EQ(CarmenMotionProfile({}).VelocityAt(At(0.0)).linear_m_s, 0.0);
}

}  // namespace
}  // namespace wsdf::synth
