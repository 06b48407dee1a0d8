#pragma once

#include <string>
#include <vector>

#include "core/map/occupancy_grid.h"
#include "core/matching/gauss_newton_scan_matcher.h"
#include "core/matching/scan_to_map_matcher.h"

namespace wsdf {

struct HectorGnMatcherOptions {
  /// The finest level; level l has resolution `map.resolution_m · 2^l`.
  OccupancyGridOptions map;
  int levels = 3;
  GaussNewtonOptions gn;

  std::string Validate() const;
};

/// The Hector SLAM baseline (Kohlbrecher et al. 2011): a pyramid of log-odds occupancy grids matched
/// coarse-to-fine by Gauss–Newton. Kept so that the WSDF + LM front-end is always measured against it.
/// Not thread-safe.
class HectorGnMatcher final : public ScanToMapMatcher {
 public:
  explicit HectorGnMatcher(const HectorGnMatcherOptions& options);

  int levels() const override { return static_cast<int>(levels_.size()); }
  void Insert(std::span<const Eigen::Vector2d> points_sensor, std::span<const double> ranges_m,
              const Pose2D& T_map_sensor) override;
  std::size_t MemoryBytes() const override;

  const OccupancyGrid& level(int index) const { return levels_[static_cast<std::size_t>(index)]; }
  /// For loading a saved map (OccupancyGrid::RestoreCell).
  OccupancyGrid& mutable_level(int index) { return levels_[static_cast<std::size_t>(index)]; }

 protected:
  ScanMatchResult MatchLevel(int level, std::span<const Eigen::Vector2d> points_sensor,
                             const Pose2D& T_map_sensor_guess, const MatchPrior* prior) const override;
  double LevelCost(int level, std::span<const Eigen::Vector2d> points_sensor,
                   const Pose2D& T_map_sensor) const override;

 private:
  std::vector<OccupancyGrid> levels_;
  GaussNewtonScanMatcher matcher_;
  GaussNewtonOptions gn_options_;
  std::vector<Eigen::Vector2d> points_map_;  // scratch
};

}  // namespace wsdf
