#include "core/matching/probability_grid.h"

#include <cassert>
#include <cmath>

namespace wsdf {

ProbabilityGrid::ProbabilityGrid(double resolution_m, const Eigen::Vector2i& origin_cell,
                                 const Eigen::Vector2i& size_cells)
    : geometry_(resolution_m),
      origin_cell_(origin_cell),
      size_cells_(size_cells.cwiseMax(Eigen::Vector2i::Zero())),
      values_(static_cast<std::size_t>(size_cells_.x()) * static_cast<std::size_t>(size_cells_.y()), 0) {}

ProbabilityGrid ProbabilityGrid::FromOccupancyGrid(const OccupancyGrid& occupancy) {
  const double resolution_m = occupancy.geometry().resolution_m();
  Eigen::Vector2i min_cell, max_cell;
  if (!occupancy.cells().Bounds(&min_cell, &max_cell)) {
    return ProbabilityGrid(resolution_m, Eigen::Vector2i::Zero(), Eigen::Vector2i::Zero());
  }
  ProbabilityGrid grid(resolution_m, min_cell, max_cell - min_cell + Eigen::Vector2i::Ones());
  occupancy.cells().ForEachCell([&grid](const Eigen::Vector2i& cell, const OccupancyCell& c) {
    if (!c.known()) return;
    const double probability = 1.0 / (1.0 + std::exp(-static_cast<double>(c.log_odds)));
    grid.Set(cell, static_cast<std::uint8_t>(std::lround(255.0 * probability)));
  });
  return grid;
}

void ProbabilityGrid::Set(const Eigen::Vector2i& cell, std::uint8_t value) {
  const Eigen::Vector2i local = cell - origin_cell_;
  assert(local.x() >= 0 && local.y() >= 0 && local.x() < size_cells_.x() && local.y() < size_cells_.y());
  values_[static_cast<std::size_t>(local.y() * size_cells_.x() + local.x())] = value;
}

}  // namespace wsdf
