#include "core/map/occupancy_grid.h"

#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(OccupancyGrid, HitCellsBecomeOccupiedAndTracedCellsFree) {
  OccupancyGrid grid(OccupancyGridOptions{});
  const std::vector<Eigen::Vector2d> points = {{1.0, 0.02}};
  grid.Insert(points, Eigen::Vector2d(0.01, 0.02));
  const GridGeometry& g = grid.geometry();
  EXPECT_NEAR(grid.Probability(g.CellOf({1.0, 0.02})), 0.9, 1e-6);
  EXPECT_NEAR(grid.Probability(g.CellOf({0.5, 0.02})), 0.4, 1e-6);
  EXPECT_NEAR(grid.Probability(g.CellOf({0.01, 0.02})), 0.4, 1e-6);  // the sensor's own cell is traced
  EXPECT_DOUBLE_EQ(grid.Probability(g.CellOf({1.5, 0.02})), 0.5);    // behind the hit: unknown
  EXPECT_DOUBLE_EQ(grid.Probability(g.CellOf({0.5, 1.0})), 0.5);
}

TEST(OccupancyGrid, EachCellIsUpdatedOncePerScanAndHitsWin) {
  OccupancyGrid grid(OccupancyGridOptions{});
  // Two beams: one ends in a cell the other passes through.
  const std::vector<Eigen::Vector2d> points = {{0.5, 0.01}, {1.0, 0.01}, {1.0, 0.02}};
  grid.Insert(points, Eigen::Vector2d(0.0, 0.01));
  EXPECT_NEAR(grid.Probability(grid.geometry().CellOf({0.5, 0.01})), 0.9, 1e-6);
  EXPECT_NEAR(grid.Probability(grid.geometry().CellOf({1.0, 0.01})), 0.9, 1e-6);  // two hits, one update
}

TEST(OccupancyGrid, ResidualIsOneMinusInterpolatedProbability) {
  OccupancyGrid grid(OccupancyGridOptions{});
  double r = 0;
  Eigen::Vector2d gradient;
  ASSERT_TRUE(grid.Evaluate({3, 3}, &r, &gradient));
  EXPECT_DOUBLE_EQ(r, 0.5);
  EXPECT_DOUBLE_EQ(gradient.norm(), 0.0);
}

TEST(OccupancyGridOptions, RejectsProbabilitiesOnTheWrongSide) {
  OccupancyGridOptions o;
  EXPECT_TRUE(o.Validate().empty());
  o.hit_probability = 0.3;
  EXPECT_FALSE(o.Validate().empty());
}

}  // namespace
}  // namespace wsdf
