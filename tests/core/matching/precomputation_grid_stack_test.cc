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

// With a pruning level the sum may stop early, but only with a value that is at most that level and at least
// the true sum; every value above the level is the exact sum.
TEST(PrecomputationGridStack, SumValuesStopsOnlyBelowThePruningLevel) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> value(0, 200), coordinate(-30, 30);
  ProbabilityGrid grid(0.05, Eigen::Vector2i(-10, -10), Eigen::Vector2i(21, 21));
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 21; ++x)
      grid.Set(Eigen::Vector2i(-10 + x, -10 + y), static_cast<std::uint8_t>(value(rng)));
  const PrecomputationGridStack stack(grid, 2);
  EXPECT_LE(stack.max_value(0), 200);
  EXPECT_EQ(stack.max_value(2), stack.max_value(0));
  int stopped = 0, exact = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Eigen::Vector2i> cells;
    const int n = 1 + trial % 50;
    for (int i = 0; i < n; ++i) cells.emplace_back(coordinate(rng), coordinate(rng));
    for (int h = 0; h <= 2; ++h) {
      const std::int64_t full = stack.SumValues(h, cells, Eigen::Vector2i::Zero());
      for (const std::int64_t level : {full - 1, full, full + 1, full / 2, 2 * full + 50}) {
        const std::int64_t pruned = stack.SumValues(h, cells, Eigen::Vector2i::Zero(), level);
        if (pruned > level) {
          ASSERT_EQ(pruned, full) << "level " << level;
          ++exact;
        } else {
          ASSERT_LE(full, pruned) << "level " << level;
          if (pruned != full) ++stopped;
        }
      }
    }
  }
  EXPECT_GT(stopped, 100);  // the early stop happens
  EXPECT_GT(exact, 100);
}

TEST(PrecomputationGridStack, EmptyGridReadsZero) {
  const ProbabilityGrid grid(0.05, Eigen::Vector2i::Zero(), Eigen::Vector2i::Zero());
  const PrecomputationGridStack stack(grid, 3);
  EXPECT_EQ(stack.Value(0, Eigen::Vector2i(0, 0)), 0);
  EXPECT_EQ(stack.Value(3, Eigen::Vector2i(-1, -1)), 0);
}

}  // namespace
}  // namespace wsdf
