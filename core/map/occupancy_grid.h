#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include <Eigen/Core>

#include "core/map/grid_geometry.h"
#include "core/map/tiled_grid.h"
#include "core/matching/scan_residual_field.h"

namespace wsdf {

struct OccupancyGridOptions {
  /// Cell edge length, metres.
  double resolution_m = 0.05;
  /// Probability that a cell a beam ends in is occupied (Hector's update_factor_occupied).
  double hit_probability = 0.9;
  /// Probability that a cell a beam passes through is occupied (Hector's update_factor_free).
  double miss_probability = 0.4;
  /// Log-odds are clamped to ±this, so that cells can change their mind.
  double max_log_odds = 10.0;

  std::string Validate() const;
};

/// One log-odds occupancy cell. `last_update` lets a scan update each cell once (a hit beats a miss).
struct OccupancyCell {
  float log_odds = 0.0f;
  std::uint32_t last_update = 0;  ///< 0 = never observed.
  bool known() const { return last_update != 0; }
};

/// A log-odds occupancy grid as in Hector SLAM (Kohlbrecher et al. 2011): beams are traced with
/// Bresenham's line, the end cell is updated as a hit and the cells before it as misses, each at most once
/// per scan. As a residual field (for the Gauss–Newton baseline) it gives r = 1 − M(p) where M is the
/// bilinear interpolation of the occupancy probability (unknown cells count as 0.5). Tiled storage that grows
/// with the explored area. Not thread-safe: one writer, or any number of readers.
class OccupancyGrid final : public ScanResidualField {
 public:
  explicit OccupancyGrid(const OccupancyGridOptions& options);

  /// Inserts one scan: hits in the map frame and the sensor position. `hits_are_returns[i]` false marks a
  /// beam that ended without a return (free space up to the point, no hit); empty means all are returns.
  void Insert(std::span<const Eigen::Vector2d> points_map, const Eigen::Vector2d& sensor_origin_map,
              std::span<const bool> hits_are_returns = {});

  /// Occupancy probability of a cell; 0.5 when unknown.
  double Probability(const Eigen::Vector2i& cell) const;
  /// Bilinear occupancy probability and its gradient (per metre) at a point.
  double InterpolatedProbability(const Eigen::Vector2d& point_map, Eigen::Vector2d* gradient) const;

  bool Evaluate(const Eigen::Vector2d& point_map, double* residual, Eigen::Vector2d* gradient) const override;
  double UnknownResidual() const override { return 0.5; }

  const GridGeometry& geometry() const { return geometry_; }
  const TiledGrid<OccupancyCell>& cells() const { return grid_; }
  /// Sets one cell as saved (loading a saved map). Later insertions count updates from past its stamp.
  void RestoreCell(const Eigen::Vector2i& index, const OccupancyCell& cell) {
    grid_.At(index) = cell;
    update_index_ = std::max(update_index_, cell.last_update);
  }
  std::size_t MemoryBytes() const { return grid_.MemoryBytes(); }

 private:
  void Update(const Eigen::Vector2i& cell, float delta_log_odds);

  OccupancyGridOptions options_;
  GridGeometry geometry_;
  float hit_log_odds_;
  float miss_log_odds_;
  std::uint32_t update_index_ = 0;
  TiledGrid<OccupancyCell> grid_;
};

}  // namespace wsdf
