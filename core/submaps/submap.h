#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/map/occupancy_grid.h"
#include "core/matching/scan_to_map_matcher.h"

namespace wsdf {

/// A local map built from a run of consecutive scans: the front-end's map pyramid (WSDF for wsdf-lm,
/// occupancy for hector-gn) plus an occupancy grid for branch-and-bound loop closure. Its cells are stored in
/// the front-end's local frame (the frame the scans were inserted in), so no resampling is ever needed;
/// `T_local_submap` is the pose of its first scan, which is the submap's node in the pose graph. A submap is
/// written only while active; Finish() freezes it and it is then shared as `std::shared_ptr<const Submap>`.
/// Not thread-safe while active; a finished one may be read from any number of threads.
class Submap {
 public:
  Submap(int id, const Pose2D& T_local_submap, std::unique_ptr<ScanToMapMatcher> matcher,
         const OccupancyGridOptions& grid_options);
  /// A finished submap restored from a saved state: its filled matcher and grid, frozen from the start.
  static std::shared_ptr<const Submap> Restore(int id, const Pose2D& T_local_submap,
                                               std::unique_ptr<ScanToMapMatcher> matcher, OccupancyGrid grid,
                                               std::size_t num_scans);

  int id() const { return id_; }
  const Pose2D& T_local_submap() const { return T_local_submap_; }
  const ScanToMapMatcher& matcher() const { return *matcher_; }
  const OccupancyGrid& grid() const { return grid_; }
  std::size_t num_scans() const { return num_scans_; }
  /// The distance between consecutive inserted scans' positions, summed (0 for a restored submap).
  double path_length_m() const { return path_length_m_; }
  bool finished() const { return finished_; }

  /// Inserts sensor-frame points seen from `T_local_sensor` into the pyramid and the grid. Asserts that the
  /// submap is not finished (a programmer error).
  void Insert(std::span<const Eigen::Vector2d> points_sensor, std::span<const double> ranges_m,
              const Pose2D& T_local_sensor);
  /// Freezes the submap: no Insert() after this.
  void Finish() { finished_ = true; }

  std::size_t MemoryBytes() const { return matcher_->MemoryBytes() + grid_.MemoryBytes(); }

 private:
  int id_;
  Pose2D T_local_submap_;
  std::unique_ptr<ScanToMapMatcher> matcher_;
  OccupancyGrid grid_;
  std::size_t num_scans_ = 0;
  double path_length_m_ = 0.0;
  Eigen::Vector2d last_position_local_ = Eigen::Vector2d::Zero();
  bool finished_ = false;
  std::vector<Eigen::Vector2d> points_local_;  // scratch
};

}  // namespace wsdf
