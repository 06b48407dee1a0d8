#include "core/matching/precomputation_grid_stack.h"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

// Every pooled value equals the brute-force maximum over its 2^h × 2^h window, also at the borders.
TEST(PrecomputationGridStack, EachDepthIsTheMaxOverItsWindow) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> value(0, 255);
  ProbabilityGrid grid(0.05, Eigen::Vector2i(-7, 3), Eigen::Vector2i(23, 17));
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 23; ++x)
      grid.Set(Eigen::Vector2i(-7 + x, 3 + y), static_cast<std::uint8_t>(value(rng)));
  const int max_depth = 4;
  const PrecomputationGridStack stack(grid, max_depth);
  ASSERT_EQ(stack.max_depth(), max_depth);
  for (int h = 0; h <= max_depth; ++h) {
    const int w = 1 << h;
    for (int y = 3 - w - 2; y < 3 + 17 + 2; ++y) {
      for (int x = -7 - w - 2; x < -7 + 23 + 2; ++x) {
        int expected = 0;
        for (int j = 0; j < w; ++j)
          for (int i = 0; i < w; ++i)
            expected = std::max<int>(expected, grid.Value(Eigen::Vector2i(x + i, y + j)));
        ASSERT_EQ(stack.Value(h, Eigen::Vector2i(x, y)), expected)
            << "depth " << h << " cell " << x << "," << y;
      }
    }
  }
  EXPECT_GT(stack.MemoryBytes(), grid.MemoryBytes() * (max_depth + 1));
}

// The hot-loop sum equals the sum of Value() over shifted cells, inside, on and beyond every border.
TEST(PrecomputationGridStack, SumValuesEqualsTheSumOfValues) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> value(0, 255), coordinate(-40, 40);
  ProbabilityGrid grid(0.05, Eigen::Vector2i(-9, 4), Eigen::Vector2i(19, 13));
  for (int y = 0; y < 13; ++y)
    for (int x = 0; x < 19; ++x)
      grid.Set(Eigen::Vector2i(-9 + x, 4 + y), static_cast<std::uint8_t>(value(rng)));
  const PrecomputationGridStack stack(grid, 3);
  std::vector<Eigen::Vector2i> cells;
  for (int i = 0; i < 200; ++i) cells.emplace_back(coordinate(rng), coordinate(rng));
  for (int h = 0; h <= 3; ++h) {
    for (const Eigen::Vector2i& offset :
         {Eigen::Vector2i(0, 0), Eigen::Vector2i(-5, 7), Eigen::Vector2i(30, -30)}) {
      std::int64_t expected = 0;
      for (const Eigen::Vector2i& cell : cells) expected += stack.Value(h, cell + offset);
      EXPECT_EQ(stack.SumValues(h, cells, offset), expected) << "depth " << h;
    }
  }
}

TEST(PrecomputationGridStack, EmptyGridReadsZero) {
  const ProbabilityGrid grid(0.05, Eigen::Vector2i::Zero(), Eigen::Vector2i::Zero());
  const PrecomputationGridStack stack(grid, 3);
  EXPECT_EQ(stack.Value(0, Eigen::Vector2i(0, 0)), 0);
  EXPECT_EQ(stack.Value(3, Eigen::Vector2i(-1, -1)), 0);
}

}  // namespace
}  // namespace wsdf
