#include "core/odometry/timed_pose_buffer.h"

#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::odometry {
namespace {

SensorTime At(double seconds) { return SensorTimeFromSeconds(seconds); }

TEST(TimedPoseBufferTest, InterpolatesBetweenPoses) {
  TimedPoseBuffer buffer(10);
  ASSERT_TRUE(buffer.Push(At(1.0), Pose2D(0.0, 0.0, 0.0)));
  ASSERT_TRUE(buffer.Push(At(2.0), Pose2D(2.0, 1.0, 0.5)));
  const Pose2D mid = *buffer.PoseAt(At(1.25));
  EXPECT_NEAR(mid.x(), 0.5, 1e-9);
  EXPECT_NEAR(mid.y(), 0.25, 1e-9);
  EXPECT_NEAR(mid.yaw(), 0.125, 1e-9);
  EXPECT_NEAR(buffer.PoseAt(At(2.0))->x(), 2.0, 1e-12);
}

TEST(TimedPoseBufferTest, YawInterpolatesTheShortWayRound) {
  TimedPoseBuffer buffer(10);
  buffer.Push(At(0.0), Pose2D(0.0, 0.0, std::numbers::pi - 0.1));
  buffer.Push(At(1.0), Pose2D(0.0, 0.0, -std::numbers::pi + 0.1));
  EXPECT_NEAR(std::abs(buffer.PoseAt(At(0.5))->yaw()), std::numbers::pi, 1e-9);
}

TEST(TimedPoseBufferTest, NothingOutsideTheSpan) {
  TimedPoseBuffer buffer(10);
  EXPECT_FALSE(buffer.PoseAt(At(1.0)).has_value());
  buffer.Push(At(1.0), Pose2D());
  buffer.Push(At(2.0), Pose2D());
  EXPECT_FALSE(buffer.PoseAt(At(0.999)).has_value());
  EXPECT_FALSE(buffer.PoseAt(At(2.001)).has_value());
}

TEST(TimedPoseBufferTest, RejectsNonIncreasingStamps) {
  TimedPoseBuffer buffer(10);
  EXPECT_TRUE(buffer.Push(At(1.0), Pose2D()));
  EXPECT_FALSE(buffer.Push(At(1.0), Pose2D(1.0, 0.0, 0.0)));
  EXPECT_FALSE(buffer.Push(At(0.5), Pose2D(1.0, 0.0, 0.0)));
  EXPECT_EQ(buffer.size(), 1u);
}

TEST(TimedPoseBufferTest, DropsOldestWhenFull) {
  TimedPoseBuffer buffer(3);
  for (int i = 0; i < 5; ++i) buffer.Push(At(i), Pose2D(i, 0.0, 0.0));
  EXPECT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.oldest().stamp, At(2.0));
  EXPECT_FALSE(buffer.PoseAt(At(1.5)).has_value());
}

}  // namespace
}  // namespace wsdf::odometry
