#include "core/map/wsdf_map.h"

#include <vector>

#include <gtest/gtest.h>

#include "core/front_end/scan_filter.h"
#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

// A straight wall at x = 2 seen from the origin: points every 1 cm along y in [-1, 1].
void IntegrateWall(WsdfMap* map, double wall_x_m = 2.0) {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> ranges;
  for (int i = -100; i <= 100; ++i) {
    points.emplace_back(wall_x_m, 0.01 * i);
    ranges.push_back(points.back().norm());
  }
  map->Integrate(points, ranges, Eigen::Vector2d::Zero());
}

TEST(WsdfMap, CellsOnTheSensorSideArePositiveAndBehindNegative) {
  WsdfMap map(WsdfMapOptions{});
  IntegrateWall(&map);
  const GridGeometry& g = map.geometry();
  const WsdfCell* front = map.FindCell(g.CellOf({1.92, 0.0}));
  const WsdfCell* behind = map.FindCell(g.CellOf({2.08, 0.0}));
  ASSERT_NE(front, nullptr);
  ASSERT_NE(behind, nullptr);
  ASSERT_TRUE(front->known());
  ASSERT_TRUE(behind->known());
  EXPECT_GT(front->distance_m, 0.0f);
  EXPECT_LT(behind->distance_m, 0.0f);
  // The cell-centre distances to the line x = 2: centres at 1.925 and 2.075.
  EXPECT_NEAR(front->distance_m, 0.075, 1e-4);
  EXPECT_NEAR(behind->distance_m, -0.075, 1e-4);
}

TEST(WsdfMap, OnlyCellsWithinRadiusKAreUpdated) {
  WsdfMapOptions options;
  options.update_radius_cells = 2;
  WsdfMap map(options);
  IntegrateWall(&map);
  const GridGeometry& g = map.geometry();
  const WsdfCell* near = map.FindCell(g.CellOf({2.0 - 2 * 0.05 + 0.01, 0.0}));  // 2 cells in front
  const WsdfCell* far = map.FindCell(g.CellOf({2.0 - 4 * 0.05 + 0.01, 0.0}));   // 4 cells in front
  ASSERT_NE(near, nullptr);
  EXPECT_TRUE(near->known());
  EXPECT_TRUE(far == nullptr || !far->known());
}

TEST(WsdfMap, SampleIsZeroOnTheSurface) {
  WsdfMap map(WsdfMapOptions{});
  IntegrateWall(&map);
  for (double y : {-0.5, -0.13, 0.0, 0.27, 0.6}) {
    const auto sample = map.Sample({2.0, y});
    ASSERT_TRUE(sample.has_value());
    EXPECT_NEAR(sample->distance_m, 0.0, 1e-4) << y;
    EXPECT_NEAR(sample->gradient.x(), -1.0, 1e-3) << y;  // distance grows towards the sensor (−x)
    EXPECT_NEAR(sample->gradient.y(), 0.0, 1e-3) << y;
  }
}

TEST(WsdfMap, BilinearGradientMatchesFiniteDifferences) {
  WsdfMapOptions options;
  options.update_radius_cells = 4;
  WsdfMap map(options);
  const auto world = testing::SyntheticWorld::Room();
  const FilteredScan scan = FilterScan(world.Scan(Pose2D(0.5, 0.5, 0.2)), ScanFilterOptions{});
  std::vector<Eigen::Vector2d> points_map = scan.points_sensor;
  for (auto& p : points_map) p = Pose2D(0.5, 0.5, 0.2) * p;
  map.Integrate(points_map, scan.ranges_m, {0.5, 0.5});
  int checked = 0;
  const double h = 1e-6;
  for (std::size_t i = 0; i < points_map.size(); i += 7) {
    // Off the grid lines (where the bilinear gradient jumps) but inside a cell.
    const Eigen::Vector2d p = points_map[i] + Eigen::Vector2d(0.0123, -0.0071);
    const auto s = map.Sample(p);
    const auto sx = map.Sample(p + Eigen::Vector2d(h, 0)), sy = map.Sample(p + Eigen::Vector2d(0, h));
    if (!s || !sx || !sy) continue;
    EXPECT_NEAR(s->gradient.x(), (sx->distance_m - s->distance_m) / h, 1e-4);
    EXPECT_NEAR(s->gradient.y(), (sy->distance_m - s->distance_m) / h, 1e-4);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(WsdfMap, UnknownAreaHasNoSample) {
  WsdfMap map(WsdfMapOptions{});
  EXPECT_FALSE(map.Sample({0, 0}).has_value());
  IntegrateWall(&map);
  EXPECT_FALSE(map.Sample({0.5, 0}).has_value());  // far in front of the wall: never updated
  double r = 0;
  Eigen::Vector2d g;
  EXPECT_FALSE(map.Evaluate({0.5, 0}, &r, &g));
  EXPECT_GT(map.UnknownResidual(), 0.0);
}

TEST(WsdfMap, IsolatedPointsGetALineAcrossTheBeam) {
  WsdfMap map(WsdfMapOptions{});
  const std::vector<Eigen::Vector2d> points = {{3.0, 0.0}};
  const std::vector<double> ranges = {3.0};
  const WsdfIntegrationStats stats = map.Integrate(points, ranges, Eigen::Vector2d::Zero());
  EXPECT_EQ(stats.hit_cells, 1u);
  EXPECT_EQ(stats.beam_normal_lines, 1u);
  const WsdfCell* front = map.FindCell(map.geometry().CellOf({2.9, 0.0}));
  ASSERT_NE(front, nullptr);
  EXPECT_GT(front->distance_m, 0.0f);
}

TEST(WsdfMap, SparseCellsFitTheirNeighbourhood) {
  WsdfMapOptions options;
  options.min_points_per_fit = 3;
  WsdfMap map(options);
  // One point per cell along a wall: every cell must borrow its neighbours' points.
  std::vector<Eigen::Vector2d> points;
  std::vector<double> ranges;
  for (int i = -10; i <= 10; ++i) {
    points.emplace_back(2.0 + 0.001, 0.05 * i + 0.025);
    ranges.push_back(points.back().norm());
  }
  const WsdfIntegrationStats stats = map.Integrate(points, ranges, Eigen::Vector2d::Zero());
  EXPECT_EQ(stats.own_fits, 0u);
  EXPECT_EQ(stats.neighbourhood_fits, stats.hit_cells);
  const auto sample = map.Sample({2.001, 0.1});
  ASSERT_TRUE(sample.has_value());
  EXPECT_NEAR(sample->distance_m, 0.0, 2e-3);
}

TEST(WsdfMap, FarObservationsDoNotOverwriteNearOnes) {
  WsdfMapOptions options;
  options.weight.skip_ratio = 0.5;
  WsdfMap map(options);
  IntegrateWall(&map);  // seen from 2 m
  const WsdfCell* before_cell = map.FindCell(map.geometry().CellOf({1.92, 0.0}));
  ASSERT_NE(before_cell, nullptr);
  const WsdfCell before = *before_cell;
  // The same wall, misplaced by 4 cm, seen from 8 m away: weight far below 50 % of the first.
  std::vector<Eigen::Vector2d> points;
  std::vector<double> ranges;
  for (int i = -100; i <= 100; ++i) {
    points.emplace_back(2.04, 0.01 * i);
    ranges.push_back(8.0);
  }
  const WsdfIntegrationStats stats = map.Integrate(points, ranges, Eigen::Vector2d(-6.0, 0.0));
  EXPECT_GT(stats.updates_skipped, 0u);
  const WsdfCell* after_cell = map.FindCell(map.geometry().CellOf({1.92, 0.0}));
  ASSERT_NE(after_cell, nullptr);
  EXPECT_FLOAT_EQ(after_cell->distance_m, before.distance_m);
}

TEST(WsdfMap, MemoryGrowsWithExploredArea) {
  WsdfMap map(WsdfMapOptions{});
  IntegrateWall(&map, 2.0);
  const std::size_t one_wall = map.MemoryBytes();
  IntegrateWall(&map, 2.0);  // same place: no growth
  EXPECT_EQ(map.MemoryBytes(), one_wall);
  IntegrateWall(&map, 20.0);  // far away: roughly one more wall's worth, not the area in between
  EXPECT_LT(map.MemoryBytes(), 4 * one_wall);
  EXPECT_GT(map.MemoryBytes(), one_wall);
}

}  // namespace
}  // namespace wsdf
