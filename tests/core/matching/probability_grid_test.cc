#include "core/matching/probability_grid.h"

#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(ProbabilityGrid, EmptyOccupancyGridGivesEmptyGrid) {
  const OccupancyGrid occupancy{OccupancyGridOptions{}};
  const ProbabilityGrid grid = ProbabilityGrid::FromOccupancyGrid(occupancy);
  EXPECT_TRUE(grid.empty());
  EXPECT_EQ(grid.Value(Eigen::Vector2i(0, 0)), 0);
}

TEST(ProbabilityGrid, HitsAreHighFreeCellsLowUnknownAndOutsideZero) {
  OccupancyGridOptions options;
  options.resolution_m = 0.1;
  OccupancyGrid occupancy(options);
  const std::vector<Eigen::Vector2d> hits = {{2.05, 0.05}, {2.05, 0.15}};
  for (int i = 0; i < 5; ++i) occupancy.Insert(hits, Eigen::Vector2d(0.05, 0.05));
  const ProbabilityGrid grid = ProbabilityGrid::FromOccupancyGrid(occupancy);
  ASSERT_FALSE(grid.empty());
  EXPECT_DOUBLE_EQ(grid.resolution_m(), 0.1);
  const Eigen::Vector2i hit(20, 0), free(10, 0), unknown(10, 5), outside(-1000, 1000);
  EXPECT_EQ(grid.Value(hit), std::lround(255.0 * occupancy.Probability(hit)));
  EXPECT_GT(grid.Value(hit), 250);
  EXPECT_LT(grid.Value(free), 40);
  EXPECT_GT(grid.Value(free), 0);  // free but known: a small probability, not zero
  EXPECT_EQ(grid.Value(unknown), 0);
  EXPECT_EQ(grid.Value(outside), 0);
  // The rectangle spans the occupancy grid's allocated tiles.
  EXPECT_EQ(grid.size_cells().x() % 32, 0);
  EXPECT_EQ(grid.MemoryBytes(), static_cast<std::size_t>(grid.size_cells().prod()));
}

TEST(ProbabilityGrid, SetThenValue) {
  ProbabilityGrid grid(0.05, Eigen::Vector2i(-3, 4), Eigen::Vector2i(5, 2));
  grid.Set(Eigen::Vector2i(-3, 4), 7);
  grid.Set(Eigen::Vector2i(1, 5), 200);
  EXPECT_EQ(grid.Value(Eigen::Vector2i(-3, 4)), 7);
  EXPECT_EQ(grid.Value(Eigen::Vector2i(1, 5)), 200);
  EXPECT_EQ(grid.Value(Eigen::Vector2i(2, 5)), 0);  // just outside
  EXPECT_EQ(grid.Value(Eigen::Vector2i(0, 4)), 0);
}

}  // namespace
}  // namespace wsdf
