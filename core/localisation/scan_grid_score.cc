#include "core/localisation/scan_grid_score.h"

#include <algorithm>
#include <cstdint>

namespace wsdf {

double ScanGridScore(const ProbabilityGrid& grid, std::span<const Eigen::Vector2d> points_sensor,
                     const Pose2D& T_grid_sensor) {
  if (points_sensor.empty()) return 0.0;
  const Eigen::Matrix2d rotation = T_grid_sensor.rotation();
  double sum = 0.0;
  for (const Eigen::Vector2d& point : points_sensor) {
    const Eigen::Vector2i cell = grid.geometry().CellOf(rotation * point + T_grid_sensor.translation());
    std::uint8_t best = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) best = std::max(best, grid.Value(cell + Eigen::Vector2i(dx, dy)));
    sum += best;
  }
  return sum / (255.0 * static_cast<double>(points_sensor.size()));
}

Eigen::Vector2d SubmapCentreGlobal(const SlamStateSubmap& submap) {
  const OccupancyGrid& grid = submap.submap->grid();
  Eigen::Vector2i min_cell, max_cell;
  Eigen::Vector2d centre_grid = Eigen::Vector2d::Zero();
  if (grid.cells().Bounds(&min_cell, &max_cell)) {
    centre_grid =
        0.5 * (min_cell + max_cell + Eigen::Vector2i::Ones()).cast<double>() * grid.geometry().resolution_m();
  }
  const Pose2D T_global_grid = submap.T_global_grid();
  return T_global_grid.rotation() * centre_grid + T_global_grid.translation();
}

}  // namespace wsdf
