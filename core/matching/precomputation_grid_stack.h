#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/matching/probability_grid.h"

namespace wsdf {

/// The max-pooled grids of branch-and-bound scan matching (Cartographer's PrecomputationGridStack2D, the
/// paper's eq. (23)): the grid at depth h holds, for each cell c, the maximum of the probability grid over
/// the 2^h × 2^h window of cells [c, c + 2^h − 1]. Depth 0 is the probability grid itself. Each depth covers
/// the probability grid's rectangle extended by 2^h − 1 cells towards −x and −y (every window that overlaps
/// it); cells outside read 0. One byte per cell. Immutable after construction; thread-safe to read.
class PrecomputationGridStack {
 public:
  /// Depths 0 .. `max_depth` (inclusive).
  PrecomputationGridStack(const ProbabilityGrid& grid, int max_depth);

  int max_depth() const { return static_cast<int>(depths_.size()) - 1; }
  /// The pooled value of `cell` at `depth` (0 .. max_depth()).
  std::uint8_t Value(int depth, const Eigen::Vector2i& cell) const {
    const Depth& d = depths_[static_cast<std::size_t>(depth)];
    const Eigen::Vector2i local = cell - d.origin_cell;
    if (local.x() < 0 || local.y() < 0 || local.x() >= d.size_cells.x() || local.y() >= d.size_cells.y())
      return 0;
    return d.values[static_cast<std::size_t>(local.y() * d.size_cells.x() + local.x())];
  }
  /// Σ Value(depth, cell + offset) over `cells`: the score of one branch-and-bound candidate (the hot loop).
  /// With `prune_at` given, the sum stops as soon as it cannot exceed `prune_at` any more (the part summed
  /// plus max_value(depth) for each cell left is ≤ prune_at) and returns that bound instead: a value
  /// ≤ prune_at, ≥ the full sum. Any result > prune_at is the exact sum.
  std::int64_t SumValues(int depth, std::span<const Eigen::Vector2i> cells, const Eigen::Vector2i& offset,
                         std::int64_t prune_at = -1) const;
  /// The largest value at `depth`.
  std::uint8_t max_value(int depth) const { return depths_[static_cast<std::size_t>(depth)].max_value; }
  std::size_t MemoryBytes() const;

 private:
  struct Depth {
    Eigen::Vector2i origin_cell;
    Eigen::Vector2i size_cells;
    std::vector<std::uint8_t> values;
    std::uint8_t max_value = 0;
  };
  std::vector<Depth> depths_;
};

}  // namespace wsdf
