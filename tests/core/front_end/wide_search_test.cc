#include "core/front_end/wide_search.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/front_end/scan_filter.h"
#include "core/map/occupancy_grid.h"
#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::vector<Eigen::Vector2d> ScanPoints(const Pose2D& T_world_sensor) {
  return FilterScan(testing::SyntheticWorld::Room().Scan(T_world_sensor, 360), ScanFilterOptions{})
      .points_sensor;
}

// The synthetic room seen from two poses (the map frame is the world frame), 5 cm cells.
const ProbabilityGrid& RoomGrid() {
  static const ProbabilityGrid grid = [] {
    OccupancyGrid occupancy{OccupancyGridOptions{}};
    for (const Pose2D& pose : {Pose2D(0.0, 0.0, 0.0), Pose2D(5.0, 2.0, 1.0)}) {
      std::vector<Eigen::Vector2d> points_map;
      for (const Eigen::Vector2d& p : ScanPoints(pose)) points_map.push_back(pose * p);
      occupancy.Insert(points_map, pose.translation());
    }
    return ProbabilityGrid::FromOccupancyGrid(occupancy);
  }();
  return grid;
}

// min_score 0.3: in this small room the scan turned by 35° and moved 1.2 m still reaches the default 0.1 near
// the odometry pose (the walls are never far), while at the truth it scores above 0.5.
WideSearchOptions On() {
  WideSearchOptions options;
  options.min_motion_m = 2.0;
  options.min_score = 0.3;
  return options;
}

TEST(WideSearchOptions, TheWindowGrowsWithTheStepUpToItsMaximum) {
  const WideSearchOptions options = On();
  EXPECT_DOUBLE_EQ(options.WindowM(0.0), 0.3);
  EXPECT_DOUBLE_EQ(options.WindowM(2.0), 0.9);
  EXPECT_DOUBLE_EQ(options.WindowM(10.0), 2.0);
}

TEST(WideSearchOptions, Validate) {
  EXPECT_EQ(WideSearchOptions{}.Validate(), "");
  EXPECT_TRUE(WideSearchOptions{}.enabled());
  WideSearchOptions off;
  off.min_motion_m = 0.0;
  EXPECT_FALSE(off.enabled());
  WideSearchOptions options;
  options.min_motion_m = -1.0;
  EXPECT_EQ(options.Validate(), "wide_search.min_motion_m must be >= 0");
  options = {};
  options.min_score = 0.0;
  EXPECT_EQ(options.Validate(), "wide_search.min_score must be in (0, 1]");
  options = {};
  options.window_per_m = -0.1;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.window_rad = 4.0;
  EXPECT_EQ(options.Validate(), "wide_search.window_rad must be in [0, 180] degrees");
  options = {};
  options.voxel_filter.max_length_m = -1.0;
  EXPECT_NE(options.Validate(), "");
}

// The odometry of a 5 m step put the robot 1.2 m to the side and turned by 35°: the scan does not fit the
// grid there, and the search finds the true pose.
TEST(WideSearch, FindsAPoseFarOutsideTheMatchersBasin) {
  const Pose2D truth(2.0, 1.0, 0.4);
  const Pose2D odometry = truth * Pose2D(0.3, 1.2, 35.0 * kDegree);
  const WideSearch search(RoomGrid(), ScanPoints(truth), On());
  EXPECT_TRUE(search.Fits(truth));
  EXPECT_FALSE(search.Fits(odometry));
  const BranchAndBoundResult found = search.Search(odometry, 5.0);
  ASSERT_TRUE(found.found);
  const Pose2D error = truth.inverse() * found.T_map_sensor;
  EXPECT_LT(error.translation().norm(), 0.05);
  EXPECT_LT(std::abs(error.yaw()), 1.0 * kDegree);
  EXPECT_GT(found.score, 0.5);
}

// The same odometry error after a 1 m step: the window (0.6 m) does not reach the true pose, so the result is
// not it.
TEST(WideSearch, TheWindowOfAShortStepDoesNotReachAFarPose) {
  const Pose2D truth(2.0, 1.0, 0.4);
  const Pose2D odometry = truth * Pose2D(0.3, 1.2, 35.0 * kDegree);
  const WideSearch search(RoomGrid(), ScanPoints(truth), On());
  const BranchAndBoundResult found = search.Search(odometry, 1.0);
  if (found.found) {
    EXPECT_GT((truth.inverse() * found.T_map_sensor).translation().norm(), 0.3);
  }
}

}  // namespace
}  // namespace wsdf
