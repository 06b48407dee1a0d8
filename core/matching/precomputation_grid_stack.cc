#include "core/matching/precomputation_grid_stack.h"

#include <algorithm>
#include <cassert>

namespace wsdf {

PrecomputationGridStack::PrecomputationGridStack(const ProbabilityGrid& grid, int max_depth) {
  assert(max_depth >= 0);
  depths_.reserve(static_cast<std::size_t>(max_depth) + 1);
  Depth base{grid.origin_cell(), grid.size_cells(), {}, 0};
  base.values.resize(static_cast<std::size_t>(base.size_cells.x()) *
                     static_cast<std::size_t>(base.size_cells.y()));
  for (int y = 0; y < base.size_cells.y(); ++y) {
    for (int x = 0; x < base.size_cells.x(); ++x) {
      base.values[static_cast<std::size_t>(y * base.size_cells.x() + x)] =
          grid.Value(base.origin_cell + Eigen::Vector2i(x, y));
    }
  }
  base.max_value = base.values.empty() ? 0 : *std::max_element(base.values.begin(), base.values.end());
  depths_.push_back(std::move(base));
  // Doubling: the 2^h window at c is the max of the four 2^(h−1) windows at c + {0, s}² with s = 2^(h−1).
  for (int h = 1; h <= max_depth; ++h) {
    const int s = 1 << (h - 1);
    const Eigen::Vector2i origin = grid.origin_cell() - Eigen::Vector2i::Constant((1 << h) - 1);
    const Eigen::Vector2i size = grid.size_cells() + Eigen::Vector2i::Constant((1 << h) - 1);
    Depth next{origin, size, {}, 0};
    next.values.resize(static_cast<std::size_t>(size.x()) * static_cast<std::size_t>(size.y()));
    const int previous = h - 1;
    for (int y = 0; y < size.y(); ++y) {
      for (int x = 0; x < size.x(); ++x) {
        const Eigen::Vector2i c = origin + Eigen::Vector2i(x, y);
        next.values[static_cast<std::size_t>(y * size.x() + x)] = std::max(
            {Value(previous, c), Value(previous, c + Eigen::Vector2i(s, 0)),
             Value(previous, c + Eigen::Vector2i(0, s)), Value(previous, c + Eigen::Vector2i(s, s))});
      }
    }
    next.max_value = depths_.back().max_value;  // max pooling keeps the maximum
    depths_.push_back(std::move(next));
  }
}

std::int64_t PrecomputationGridStack::SumValues(int depth, std::span<const Eigen::Vector2i> cells,
                                                const Eigen::Vector2i& offset, std::int64_t prune_at) const {
  const Depth& d = depths_[static_cast<std::size_t>(depth)];
  const int shift_x = offset.x() - d.origin_cell.x(), shift_y = offset.y() - d.origin_cell.y();
  const auto width = static_cast<unsigned>(d.size_cells.x()),
             height = static_cast<unsigned>(d.size_cells.y());
  const std::uint8_t* values = d.values.data();
  // In blocks of kBlock cells; after each, stop if even the best values for the rest cannot lift the sum
  // above prune_at (exact: such a candidate is pruned whatever its remaining cells hold).
  constexpr std::size_t kBlock = 8;
  const std::size_t n = cells.size();
  std::int64_t sum = 0;
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t end = std::min(n, begin + kBlock);
    for (std::size_t i = begin; i < end; ++i) {
      // Negative coordinates wrap to large unsigned values: one comparison per axis checks both bounds.
      const auto x = static_cast<unsigned>(cells[i].x() + shift_x),
                 y = static_cast<unsigned>(cells[i].y() + shift_y);
      if (x < width && y < height) sum += values[static_cast<std::size_t>(y) * width + x];
    }
    const std::int64_t bound = sum + static_cast<std::int64_t>(n - end) * d.max_value;
    if (bound <= prune_at) return bound;
  }
  return sum;
}

std::size_t PrecomputationGridStack::MemoryBytes() const {
  std::size_t bytes = 0;
  for (const Depth& d : depths_) bytes += d.values.size();
  return bytes;
}

}  // namespace wsdf
