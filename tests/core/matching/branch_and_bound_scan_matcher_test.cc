#include "core/matching/branch_and_bound_scan_matcher.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/front_end/scan_filter.h"
#include "core/map/occupancy_grid.h"
#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

std::vector<Eigen::Vector2d> ScanPoints(const testing::SyntheticWorld& world, const Pose2D& T_world_sensor,
                                        int beams = 360) {
  return FilterScan(world.Scan(T_world_sensor, beams), ScanFilterOptions{}).points_sensor;
}

// The synthetic room mapped from a few known poses (the map frame is the world frame).
ProbabilityGrid RoomGrid(double resolution_m) {
  const auto world = testing::SyntheticWorld::Room();
  OccupancyGridOptions options;
  options.resolution_m = resolution_m;
  OccupancyGrid occupancy(options);
  for (const Pose2D& pose : {Pose2D(0.0, 0.0, 0.0), Pose2D(5.0, 2.0, 1.0), Pose2D(-2.5, 3.0, -2.0),
                             Pose2D(6.5, -1.5, 2.5), Pose2D(8.7, 2.0, 0.0)}) {
    const FilteredScan scan = FilterScan(world.Scan(pose, 720), ScanFilterOptions{});
    std::vector<Eigen::Vector2d> points_map;
    for (const Eigen::Vector2d& p : scan.points_sensor) points_map.push_back(pose * p);
    occupancy.Insert(points_map, pose.translation());
  }
  return ProbabilityGrid::FromOccupancyGrid(occupancy);
}

const ProbabilityGrid& Room5cm() {
  static const ProbabilityGrid grid = RoomGrid(0.05);
  return grid;
}

// A ±1.5 m, ±0.4 rad window over the room, depth 5.
BranchAndBoundOptions SmallWindow() {
  BranchAndBoundOptions options;
  options.window_x_m = 1.5;
  options.window_y_m = 1.5;
  options.window_yaw_rad = 0.4;
  options.branch_and_bound_depth = 5;
  return options;
}

TEST(BranchAndBoundOptions, Validate) {
  EXPECT_EQ(BranchAndBoundOptions{}.Validate(), "");
  BranchAndBoundOptions options;
  options.window_x_m = -1.0;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.min_score = 1.5;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.branch_and_bound_depth = -1;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.max_range_m = 0.0;
  EXPECT_NE(options.Validate(), "");
}

TEST(BranchAndBoundScanMatcher, FindsAKnownOffset) {
  const auto world = testing::SyntheticWorld::Room();
  const BranchAndBoundScanMatcher matcher(Room5cm(), SmallWindow());
  const Pose2D truth(1.0, 0.5, 0.3);
  const Pose2D guess(truth.x() + 0.8, truth.y() - 0.6, truth.yaw() + 0.2);
  const BranchAndBoundResult result = matcher.Match(guess, ScanPoints(world, truth));
  ASSERT_TRUE(result.found);
  EXPECT_GT(result.score, 0.8);
  EXPECT_LT((result.T_map_sensor.translation() - truth.translation()).norm(), 0.075);
  EXPECT_LE(std::abs(NormalizeAngle(result.T_map_sensor.yaw() - truth.yaw())),
            result.diagnostics.angular_step_rad);
  // Eq. (19) with d_max the farthest point of the scan (≈ 9 m in this room) and r = 5 cm.
  EXPECT_GT(result.diagnostics.angular_step_rad, 0.003);
  EXPECT_LT(result.diagnostics.angular_step_rad, 0.01);
  EXPECT_EQ(result.diagnostics.linear_bounds_cells, Eigen::Vector2i(30, 30));
  EXPECT_EQ(result.diagnostics.candidates, result.diagnostics.angles * 61u * 61u);
  // The point of branch and bound: a small part of the window is scored.
  EXPECT_LT(result.diagnostics.nodes_visited, result.diagnostics.candidates / 20);
}

// The window of the call instead of the options' (the back-end's tracked searches): the same optimum when
// the truth lies inside it, a much smaller search, and nothing outside it.
TEST(BranchAndBoundScanMatcher, MatchInWindowSearchesOnlyItsOwnWindow) {
  const auto world = testing::SyntheticWorld::Room();
  const BranchAndBoundScanMatcher matcher(Room5cm(), SmallWindow());
  const Pose2D truth(1.0, 0.5, 0.3);
  const std::vector<Eigen::Vector2d> points = ScanPoints(world, truth);
  const Pose2D near_guess(truth.x() + 0.2, truth.y() - 0.15, truth.yaw() + 0.05);
  const BranchAndBoundResult wide = matcher.Match(near_guess, points);
  const BranchAndBoundResult small = matcher.MatchInWindow(near_guess, points, 0.4, 0.3, 0.1);
  ASSERT_TRUE(wide.found);
  ASSERT_TRUE(small.found);
  EXPECT_EQ(small.diagnostics.linear_bounds_cells, Eigen::Vector2i(8, 6));
  EXPECT_LT(small.diagnostics.candidates, wide.diagnostics.candidates / 20);
  EXPECT_LT((small.T_map_sensor.translation() - truth.translation()).norm(), 0.075);
  EXPECT_NEAR(small.score, wide.score, 1e-12);
  // The truth 0.8 m off the guess, outside a 0.3 m window: the best pose found stays inside the window.
  const Pose2D far_guess(truth.x() + 0.8, truth.y(), truth.yaw());
  const BranchAndBoundResult outside = matcher.MatchInWindow(far_guess, points, 0.3, 0.3, 0.1);
  if (outside.found) {
    EXPECT_LE(std::abs(outside.T_map_sensor.x() - far_guess.x()), 0.3 + 1e-9);
    EXPECT_LT(outside.score, wide.score);
  }
}

// Over many random cases (grids, poses, windows, depths), branch and bound returns the same score as scoring
// every candidate: no block holding the optimum is pruned.
TEST(BranchAndBoundScanMatcher, NeverPrunesTheOptimum) {
  const auto world = testing::SyntheticWorld::Room();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(-3.0, 7.0), y(-2.0, 4.0), yaw(-3.1, 3.1), offset(-0.3, 0.3),
      yaw_offset(-0.1, 0.1), window(0.05, 0.35), yaw_window(0.0, 0.08);
  std::uniform_int_distribution<int> depth(0, 6), stride(1, 8), value(0, 255);
  // A noise grid too: the bounds are loose there, which exercises pruning differently.
  ProbabilityGrid noise(0.05, Eigen::Vector2i(-80, -60), Eigen::Vector2i(250, 170));
  for (int cy = -60; cy < 110; ++cy)
    for (int cx = -80; cx < 170; ++cx)
      noise.Set(Eigen::Vector2i(cx, cy), static_cast<std::uint8_t>(value(rng)));
  for (int i = 0; i < 120; ++i) {
    BranchAndBoundOptions options;
    options.window_x_m = window(rng);
    options.window_y_m = window(rng);
    options.window_yaw_rad = yaw_window(rng);
    options.branch_and_bound_depth = depth(rng);
    options.min_score = 0.0;
    const BranchAndBoundScanMatcher matcher(i % 4 == 3 ? noise : Room5cm(), options);
    const Pose2D truth(x(rng), y(rng), yaw(rng));
    const std::vector<Eigen::Vector2d> all = ScanPoints(world, truth);
    std::vector<Eigen::Vector2d> points;
    for (std::size_t k = 0; k < all.size(); k += static_cast<std::size_t>(stride(rng)))
      points.push_back(all[k]);
    const Pose2D guess(truth.x() + offset(rng), truth.y() + offset(rng), truth.yaw() + yaw_offset(rng));
    const BranchAndBoundResult fast = matcher.Match(guess, points);
    const BranchAndBoundResult exhaustive = matcher.MatchExhaustive(guess, points);
    ASSERT_TRUE(exhaustive.found);
    ASSERT_TRUE(fast.found);
    ASSERT_EQ(fast.score, exhaustive.score) << "case " << i << " depth " << options.branch_and_bound_depth;
    EXPECT_EQ(exhaustive.diagnostics.leaves_scored, exhaustive.diagnostics.candidates);
    EXPECT_EQ(fast.diagnostics.candidates, exhaustive.diagnostics.candidates);
  }
}

TEST(BranchAndBoundScanMatcher, RejectsBelowMinScore) {
  const auto world = testing::SyntheticWorld::Room();
  BranchAndBoundOptions options;
  options.window_x_m = 0.3;
  options.window_y_m = 0.3;
  options.window_yaw_rad = 0.05;
  options.branch_and_bound_depth = 3;
  options.min_score = 0.0;
  const Pose2D truth(0.5, 1.0, -0.7);
  const std::vector<Eigen::Vector2d> points = ScanPoints(world, truth);
  const double best = BranchAndBoundScanMatcher(Room5cm(), options).MatchExhaustive(truth, points).score;
  ASSERT_GT(best, 0.5);

  options.min_score = best;  // reachable: accepted
  EXPECT_TRUE(BranchAndBoundScanMatcher(Room5cm(), options).Match(truth, points).found);
  options.min_score = best + 0.01;  // beyond the optimum: rejected by the search itself
  const BranchAndBoundResult rejected = BranchAndBoundScanMatcher(Room5cm(), options).Match(truth, points);
  EXPECT_FALSE(rejected.found);
  EXPECT_EQ(rejected.score, 0.0);
  EXPECT_EQ(BranchAndBoundScanMatcher(Room5cm(), options).MatchExhaustive(truth, points).found, false);

  // Far off the map nothing scores.
  options.min_score = 0.1;
  const BranchAndBoundScanMatcher matcher(Room5cm(), options);
  EXPECT_FALSE(matcher.Match(Pose2D(100.0, 100.0, 0.0), points).found);
  // No points: nothing to match.
  const BranchAndBoundResult empty = matcher.Match(truth, std::vector<Eigen::Vector2d>{});
  EXPECT_FALSE(empty.found);
  EXPECT_EQ(empty.diagnostics.points, 0u);
}

TEST(BranchAndBoundScanMatcher, FullWindowRelocalisesWithoutAGuess) {
  const auto world = testing::SyntheticWorld::Room();
  const ProbabilityGrid grid = RoomGrid(0.1);
  BranchAndBoundOptions options;
  options.branch_and_bound_depth = 6;
  const BranchAndBoundScanMatcher matcher(grid, options);
  for (const Pose2D& truth : {Pose2D(0.5, 2.0, 2.5), Pose2D(6.0, -2.0, -1.2)}) {
    const BranchAndBoundResult result = matcher.MatchFullWindow(ScanPoints(world, truth));
    ASSERT_TRUE(result.found);
    EXPECT_LT((result.T_map_sensor.translation() - truth.translation()).norm(), 0.15);
    EXPECT_LT(std::abs(NormalizeAngle(result.T_map_sensor.yaw() - truth.yaw())), 0.03);
    // Every rotation was considered and the window covers the grid.
    EXPECT_GT(static_cast<double>(result.diagnostics.angles) * result.diagnostics.angular_step_rad, 6.28);
    EXPECT_GE(2 * result.diagnostics.linear_bounds_cells.x(), grid.size_cells().x());
  }
}

TEST(BranchAndBoundScanMatcher, FullWindowAtRotationsSearchesOnlyNearThem) {
  const auto world = testing::SyntheticWorld::Room();
  const ProbabilityGrid grid = RoomGrid(0.1);
  BranchAndBoundOptions options;
  options.branch_and_bound_depth = 6;
  const BranchAndBoundScanMatcher matcher(grid, options);
  const Pose2D truth(6.0, -2.0, -1.2);
  const std::vector<Eigen::Vector2d> points = ScanPoints(world, truth);
  const BranchAndBoundResult full = matcher.MatchFullWindow(points);
  // Around the right rotation (and a wrong one): the same pose, from a fraction of the rotations.
  const std::vector<double> yaws{-1.2 + 0.02, 1.0};
  const BranchAndBoundResult near = matcher.MatchFullWindowAtRotations(points, yaws, 0.05);
  ASSERT_TRUE(near.found);
  EXPECT_LT((near.T_map_sensor.translation() - truth.translation()).norm(), 0.15);
  EXPECT_LT(std::abs(NormalizeAngle(near.T_map_sensor.yaw() - truth.yaw())), 0.03);
  EXPECT_LT(4 * near.diagnostics.angles, full.diagnostics.angles);
  EXPECT_GE(2 * near.diagnostics.linear_bounds_cells.x(), grid.size_cells().x());
  // Only near a wrong rotation: not the true pose.
  const std::vector<double> wrong{-1.2 + 1.5};
  const BranchAndBoundResult off = matcher.MatchFullWindowAtRotations(points, wrong, 0.05);
  EXPECT_FALSE(off.found && std::abs(NormalizeAngle(off.T_map_sensor.yaw() - truth.yaw())) < 0.1);
  EXPECT_FALSE(matcher.MatchFullWindowAtRotations(points, std::vector<double>{}, 0.05).found);
}

TEST(BranchAndBoundScanMatcher, IgnoresPointsBeyondMaxRange) {
  const auto world = testing::SyntheticWorld::Room();
  BranchAndBoundOptions options;
  options.window_x_m = 0.2;
  options.window_y_m = 0.2;
  options.window_yaw_rad = 0.05;
  options.max_range_m = 4.0;
  const BranchAndBoundScanMatcher matcher(Room5cm(), options);
  std::vector<Eigen::Vector2d> points = ScanPoints(world, Pose2D(0.0, 0.0, 0.0));
  points.push_back(Eigen::Vector2d(std::nan(""), 1.0));
  std::size_t near = 0;
  for (const Eigen::Vector2d& p : points) near += p.allFinite() && p.norm() <= 4.0 ? 1u : 0u;
  const BranchAndBoundResult result = matcher.Match(Pose2D(), points);
  EXPECT_EQ(result.diagnostics.points, near);
  EXPECT_LT(result.diagnostics.points, points.size());
}

}  // namespace
}  // namespace wsdf
