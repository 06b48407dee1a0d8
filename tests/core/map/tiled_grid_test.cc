#include "core/map/tiled_grid.h"

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(TiledGrid, ReadsDefaultWhereNothingWasWritten) {
  TiledGrid<int> grid;
  EXPECT_EQ(grid.Find({0, 0}), nullptr);
  EXPECT_EQ(grid.tile_count(), 0u);
  Eigen::Vector2i lo, hi;
  EXPECT_FALSE(grid.Bounds(&lo, &hi));
}

TEST(TiledGrid, StoresCellsAcrossNegativeAndPositiveIndices) {
  TiledGrid<int> grid;
  grid.At({-1, -1}) = 7;
  grid.At({0, 0}) = 8;
  grid.At({1000, -2000}) = 9;
  ASSERT_NE(grid.Find({-1, -1}), nullptr);
  EXPECT_EQ(*grid.Find({-1, -1}), 7);
  EXPECT_EQ(*grid.Find({0, 0}), 8);
  EXPECT_EQ(*grid.Find({1000, -2000}), 9);
  EXPECT_EQ(*grid.Find({-2, -1}), 0);  // same tile as (-1, -1), never written
  EXPECT_EQ(grid.tile_count(), 3u);
  Eigen::Vector2i lo, hi;
  ASSERT_TRUE(grid.Bounds(&lo, &hi));
  EXPECT_EQ(lo, Eigen::Vector2i(-32, -2016));
  EXPECT_EQ(hi, Eigen::Vector2i(1023, 31));
}

TEST(TiledGrid, MemoryIsProportionalToTouchedTiles) {
  TiledGrid<float> grid;
  grid.At({0, 0}) = 1.0f;
  const std::size_t one = grid.MemoryBytes();
  grid.At({5000, 5000}) = 1.0f;  // a far corner: one more tile and a pointer index, not 5000² cells
  EXPECT_EQ(grid.tile_count(), 2u);
  EXPECT_LT(grid.MemoryBytes(), 2 * one + 8 * 200 * 200);
}

TEST(TiledGrid, VisitsEveryCellOfAllocatedTiles) {
  TiledGrid<int> grid;
  grid.At({3, 4}) = 5;
  grid.At({-40, 2}) = 6;
  int cells = 0, sum = 0;
  grid.ForEachCell([&](const Eigen::Vector2i& index, int value) {
    ++cells;
    sum += value;
    if (value == 5) {
      EXPECT_EQ(index, Eigen::Vector2i(3, 4));
    }
    if (value == 6) {
      EXPECT_EQ(index, Eigen::Vector2i(-40, 2));
    }
  });
  EXPECT_EQ(cells, 2 * TiledGrid<int>::kCellsPerTile);
  EXPECT_EQ(sum, 11);
}

}  // namespace
}  // namespace wsdf
