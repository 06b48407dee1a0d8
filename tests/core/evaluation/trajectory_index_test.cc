#include "core/evaluation/trajectory_index.h"

#include <limits>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TrajectoryIndex ThreePoses() {
  // Deliberately out of order: the index sorts.
  return TrajectoryIndex({{2.0, Pose2D(2, 0, 0)}, {0.0, Pose2D(0, 0, 0)}, {1.0, Pose2D(1, 0, 0)}});
}

TEST(TrajectoryIndexTest, SortsByStamp) {
  const TrajectoryIndex index = ThreePoses();
  ASSERT_EQ(index.size(), 3u);
  EXPECT_EQ(index[0].stamp_s, 0.0);
  EXPECT_EQ(index[2].stamp_s, 2.0);
}

TEST(TrajectoryIndexTest, FindsNearestStampWithinTolerance) {
  const TrajectoryIndex index = ThreePoses();
  EXPECT_EQ(index.FindNearest(1.004, 0.01), 1u);
  EXPECT_EQ(index.FindNearest(0.996, 0.01), 1u);
  EXPECT_EQ(index.FindNearest(-0.005, 0.01), 0u);
  EXPECT_EQ(index.FindNearest(2.009, 0.01), 2u);
  EXPECT_EQ(index.FindNearest(1.6, 0.5), 2u);
}

TEST(TrajectoryIndexTest, RejectsStampsBeyondTolerance) {
  const TrajectoryIndex index = ThreePoses();
  EXPECT_EQ(index.FindNearest(1.02, 0.01), std::nullopt);
  EXPECT_EQ(index.FindNearest(-1.0, 0.01), std::nullopt);
  EXPECT_EQ(index.FindNearest(5.0, 0.01), std::nullopt);
  EXPECT_EQ(index.FindNearest(std::numeric_limits<double>::quiet_NaN(), 100.0), std::nullopt);
}

TEST(TrajectoryIndexTest, TieGoesToTheEarlierPose) { EXPECT_EQ(ThreePoses().FindNearest(0.5, 1.0), 0u); }

TEST(TrajectoryIndexTest, EmptyTrajectoryMatchesNothing) {
  EXPECT_EQ(TrajectoryIndex({}).FindNearest(0.0, 1.0), std::nullopt);
}

}  // namespace
}  // namespace wsdf
