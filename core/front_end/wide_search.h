#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/adaptive_voxel_filter.h"
#include "core/matching/branch_and_bound_scan_matcher.h"
#include "core/matching/probability_grid.h"

namespace wsdf {

/// The front-end's recovery after a long step (scans dropped, a gap in the log): over a few metres wheel
/// odometry's heading error can reach 30–40° and its position error a metre or more, beyond the reach of the
/// rotation hypotheses and of the matcher's basin, so the match lands beside the map. After such a step
/// (odometry moved at least `min_motion_m`) the front-end checks its own pose against the occupancy grid of
/// the submap it matched: if no pose within ±local_window_m/rad of it reaches `min_score` (mean
/// probability of the scan's cells: the scan does not fit there at all), the scan is searched by branch and
/// bound around the odometry prediction, ±min(max_window_m, window_base_m + window_per_m · step) and
/// ±window_rad, and the best pose, if it reaches `min_score`, replaces the front-end's. Only then: over 51
/// drifting logs the search's best pose disagreed with the front-end's 176 times and was the wrong one in
/// 163 of them (a corridor's other end fits as well), docs/BENCHMARKS.md §9.12. The window grows with the
/// step because the odometry's error does, and stays short of the step itself so that the place the robot
/// left (which a corridor makes look alike) is outside it. Needs submaps (the front-end-only map keeps no
/// occupancy grid).
struct WideSearchOptions {
  /// Check a scan whose odometry moved at least this far since the previous scan; 0: off.
  double min_motion_m = 1.0;
  double min_score = 0.1;
  double local_window_m = 0.1;
  double local_window_rad = 0.03490658503988659;  // 2°
  double window_base_m = 0.3;
  double window_per_m = 0.3;
  double max_window_m = 2.0;
  double window_rad = 0.7853981633974483;  // 45°
  int branch_and_bound_depth = 6;
  double max_range_m = 20.0;  ///< Scan points farther than this are left out of the searches.
  AdaptiveVoxelFilterOptions voxel_filter;

  bool enabled() const { return min_motion_m > 0.0; }
  /// The wide window's half-width in x and y for an odometry step of `step_m`.
  double WindowM(double step_m) const;
  std::string Validate() const;
};

/// One scan's searches on one submap's probability grid (WideSearchOptions). Fits() scores every pose of its
/// small window on the grid itself (no precomputation: it runs after every long step); Search() builds the
/// max-pooled grids of a full branch and bound (~35 ms for a 50 m submap on the 2-core machine), so it is
/// meant for the rare scan that does not fit. Pure computation; const methods are thread-safe.
class WideSearch {
 public:
  /// `points_sensor` are the scan's points (voxel-filtered here); `grid` must not be empty and must outlive
  /// this object.
  WideSearch(const ProbabilityGrid& grid, std::span<const Eigen::Vector2d> points_sensor,
             const WideSearchOptions& options);

  /// Whether some pose within the local window around `T_map_sensor` reaches min_score.
  bool Fits(const Pose2D& T_map_sensor) const;
  /// The best pose within the wide window around `predicted_T_map_sensor` for an odometry step of
  /// `step_m`; found only at min_score or above.
  BranchAndBoundResult Search(const Pose2D& predicted_T_map_sensor, double step_m) const;

 private:
  const ProbabilityGrid& grid_;
  WideSearchOptions options_;
  BranchAndBoundScanMatcher local_matcher_;  // depth 0: scores every candidate on the grid itself
  std::vector<Eigen::Vector2d> points_sensor_;
};

}  // namespace wsdf
