#include "core/matching/adaptive_voxel_filter.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

// A dense wall: points every 1 cm along x from 0 to 10 m.
std::vector<Eigen::Vector2d> Wall() {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 1000; ++i) points.emplace_back(0.01 * i + 0.005, 2.0);
  return points;
}

TEST(AdaptiveVoxelFilter, KeepsTheFirstPointOfEachVoxelInInputOrder) {
  const std::vector<Eigen::Vector2d> points = {{0.1, 0.1}, {0.2, 0.2}, {1.1, 0.1}, {0.3, 0.4}, {-0.1, 0.1}};
  const std::vector<Eigen::Vector2d> kept = AdaptiveVoxelFilter::FilterWithLength(points, 0.5);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0], points[0]);  // voxel (0, 0): the first of three
  EXPECT_EQ(kept[1], points[2]);  // voxel (2, 0)
  EXPECT_EQ(kept[2], points[4]);  // voxel (−1, 0): floor, not truncation
}

TEST(AdaptiveVoxelFilter, CoarsestVoxelWhenItKeepsEnough) {
  AdaptiveVoxelFilterOptions options;
  options.max_length_m = 0.5;
  options.min_num_points = 10;
  const std::vector<Eigen::Vector2d> kept = AdaptiveVoxelFilter(options).Filter(Wall());
  EXPECT_EQ(kept.size(), 20u);  // 10 m / 0.5 m
}

TEST(AdaptiveVoxelFilter, ShrinksTheVoxelUntilMinNumPointsSurvive) {
  AdaptiveVoxelFilterOptions options;
  options.max_length_m = 0.9;
  options.min_num_points = 100;
  const std::vector<Eigen::Vector2d> kept = AdaptiveVoxelFilter(options).Filter(Wall());
  EXPECT_GE(kept.size(), 100u);
  EXPECT_LT(kept.size(), 130u);  // the largest edge that keeps 100, to the binary search's precision
}

TEST(AdaptiveVoxelFilter, SmallScansAndDisabledFilterKeepEverything) {
  AdaptiveVoxelFilterOptions options;
  options.min_num_points = 2000;
  EXPECT_EQ(AdaptiveVoxelFilter(options).Filter(Wall()).size(), 1000u);
  options.min_num_points = 10;
  options.max_length_m = 0.0;
  EXPECT_EQ(AdaptiveVoxelFilter(options).Filter(Wall()).size(), 1000u);
}

TEST(AdaptiveVoxelFilter, DropsNonFiniteAndHugePoints) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector2d> points = {{nan, 0.0}, {1.0, 1.0}, {1e300, 0.0}, {0.0, -1e300}};
  const std::vector<Eigen::Vector2d> kept = AdaptiveVoxelFilter::FilterWithLength(points, 0.5);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], points[1]);
}

}  // namespace
}  // namespace wsdf
