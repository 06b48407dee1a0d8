#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/map/grid_geometry.h"
#include "core/map/occupancy_grid.h"

namespace wsdf {

/// A dense, compact occupancy-probability grid for correlative scan matching: one byte per cell over a
/// rectangle of cells, value = round(255 · p). Unknown cells and cells outside the rectangle read 0, so that
/// a scan point scores only where a wall has been seen. Immutable after construction; thread-safe to read.
class ProbabilityGrid {
 public:
  /// An all-zero grid of `size_cells` cells whose first cell is `origin_cell`.
  ProbabilityGrid(double resolution_m, const Eigen::Vector2i& origin_cell, const Eigen::Vector2i& size_cells);

  /// The known cells of an occupancy grid (its allocated bounds); empty when the grid is empty.
  static ProbabilityGrid FromOccupancyGrid(const OccupancyGrid& occupancy);

  /// Sets one cell (only while building); `cell` must lie inside the rectangle.
  void Set(const Eigen::Vector2i& cell, std::uint8_t value);
  /// Round(255 · p) of a cell; 0 outside the rectangle or where unknown.
  std::uint8_t Value(const Eigen::Vector2i& cell) const {
    const Eigen::Vector2i local = cell - origin_cell_;
    if (local.x() < 0 || local.y() < 0 || local.x() >= size_cells_.x() || local.y() >= size_cells_.y())
      return 0;
    return values_[static_cast<std::size_t>(local.y() * size_cells_.x() + local.x())];
  }

  const GridGeometry& geometry() const { return geometry_; }
  double resolution_m() const { return geometry_.resolution_m(); }
  const Eigen::Vector2i& origin_cell() const { return origin_cell_; }
  const Eigen::Vector2i& size_cells() const { return size_cells_; }
  bool empty() const { return values_.empty(); }
  std::size_t MemoryBytes() const { return values_.size(); }

 private:
  GridGeometry geometry_;
  Eigen::Vector2i origin_cell_;
  Eigen::Vector2i size_cells_;
  std::vector<std::uint8_t> values_;
};

}  // namespace wsdf
