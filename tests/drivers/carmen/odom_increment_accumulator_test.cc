#include "drivers/carmen/odom_increment_accumulator.h"

#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::carmen {
namespace {

TEST(OdomIncrementAccumulatorTest, NoPoseBeforeTheFirstOdom) {
  OdomIncrementAccumulator accumulator;
  EXPECT_FALSE(accumulator.AddLaser(Pose2D()).has_value());
  EXPECT_FALSE(accumulator.accumulated().has_value());
}

TEST(OdomIncrementAccumulatorTest, StartsAtTheFirstOdomAndComposesIncrements) {
  OdomIncrementAccumulator accumulator;
  accumulator.AddOdom(Pose2D(2, 3, 0));
  accumulator.AddOdom(Pose2D(2, 3, std::numbers::pi / 2));
  accumulator.AddOdom(Pose2D(2, 4, std::numbers::pi / 2));
  const std::optional<Pose2D> pose = accumulator.AddLaser(Pose2D(9, 9, 0));
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x(), 2, 1e-12);
  EXPECT_NEAR(pose->y(), 4, 1e-12);
  EXPECT_NEAR(pose->yaw(), std::numbers::pi / 2, 1e-12);
}

TEST(OdomIncrementAccumulatorTest, SkipsTheReanchoringStepAcrossALaserMessage) {
  OdomIncrementAccumulator accumulator;
  accumulator.AddOdom(Pose2D(0, 0, 0));
  accumulator.AddOdom(Pose2D(1, 0, 0));
  accumulator.AddLaser(Pose2D(50, -20, 3));
  accumulator.AddOdom(Pose2D(50, -20, 3));  // Re-anchored at the corrected scan pose: not odometry.
  accumulator.AddOdom(Pose2D(50, -20, 3.5));
  ASSERT_TRUE(accumulator.accumulated().has_value());
  EXPECT_NEAR(accumulator.accumulated()->x(), 1, 1e-12);
  EXPECT_NEAR(accumulator.accumulated()->y(), 0, 1e-12);
  EXPECT_NEAR(accumulator.accumulated()->yaw(), 0.5, 1e-12);
  EXPECT_EQ(accumulator.reanchorings(), 1u);
}

TEST(OdomIncrementAccumulatorTest, ComposesTheStepAcrossALaserMessageWithoutReanchoring) {
  OdomIncrementAccumulator accumulator;
  accumulator.AddOdom(Pose2D(0, 0, 0));
  accumulator.AddLaser(Pose2D(0.1, 0, 0));  // Raw log: the scan's pose is odometry, not an anchor.
  accumulator.AddOdom(Pose2D(0.2, 0, 0));
  ASSERT_TRUE(accumulator.accumulated().has_value());
  EXPECT_NEAR(accumulator.accumulated()->x(), 0.2, 1e-12);
  EXPECT_EQ(accumulator.reanchorings(), 0u);
}

TEST(OdomIncrementAccumulatorTest, LaserReturnsPoseAtLastOdomBeforeIt) {
  OdomIncrementAccumulator accumulator;
  accumulator.AddOdom(Pose2D(0, 0, 0));
  accumulator.AddOdom(Pose2D(0.5, 0, 0));
  const std::optional<Pose2D> first = accumulator.AddLaser(Pose2D());
  const std::optional<Pose2D> second = accumulator.AddLaser(Pose2D());  // Two scans, no ODOM between them.
  ASSERT_TRUE(first && second);
  EXPECT_DOUBLE_EQ(first->x(), 0.5);
  EXPECT_DOUBLE_EQ(second->x(), 0.5);
}

}  // namespace
}  // namespace wsdf::carmen
