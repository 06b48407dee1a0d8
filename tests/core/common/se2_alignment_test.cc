#include "core/common/se2_alignment.h"

#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(Se2AlignmentTest, RecoversAKnownRigidTransform) {
  const Pose2D T_target_source(5.0, -3.0, 0.7);
  const std::vector<Eigen::Vector2d> source = {{0, 0}, {1, 0}, {1, 2}, {-3, 0.5}};
  std::vector<Eigen::Vector2d> target;
  for (const Eigen::Vector2d& point : source) target.push_back(T_target_source * point);
  const Pose2D aligned = AlignPointSets(source, target);
  EXPECT_NEAR(aligned.x(), 5.0, 1e-12);
  EXPECT_NEAR(aligned.y(), -3.0, 1e-12);
  EXPECT_NEAR(aligned.yaw(), 0.7, 1e-12);
}

TEST(Se2AlignmentTest, RecoversRotationNearPi) {
  const Pose2D T_target_source(0.0, 1.0, 3.1);
  const std::vector<Eigen::Vector2d> source = {{0, 0}, {2, 0}, {0, 1}};
  std::vector<Eigen::Vector2d> target;
  for (const Eigen::Vector2d& point : source) target.push_back(T_target_source * point);
  EXPECT_NEAR(AlignPointSets(source, target).yaw(), 3.1, 1e-12);
}

TEST(Se2AlignmentTest, SinglePointGivesPureTranslation) {
  const std::vector<Eigen::Vector2d> source = {{1, 1}};
  const std::vector<Eigen::Vector2d> target = {{4, -2}};
  const Pose2D aligned = AlignPointSets(source, target);
  EXPECT_DOUBLE_EQ(aligned.yaw(), 0.0);
  EXPECT_DOUBLE_EQ(aligned.x(), 3.0);
  EXPECT_DOUBLE_EQ(aligned.y(), -3.0);
}

TEST(Se2AlignmentTest, SymmetricNoiseDoesNotMoveTheCentroid) {
  const std::vector<Eigen::Vector2d> source = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  const std::vector<Eigen::Vector2d> target = {{0, 0.1}, {1, -0.1}, {2, 0.1}, {3, -0.1}};
  const Pose2D aligned = AlignPointSets(source, target);
  EXPECT_NEAR((aligned * Eigen::Vector2d(1.5, 0.0) - Eigen::Vector2d(1.5, 0.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace wsdf
