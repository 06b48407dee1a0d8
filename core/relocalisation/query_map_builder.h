#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "core/front_end/front_end.h"
#include "core/map/occupancy_grid.h"
#include "core/matching/probability_grid.h"

namespace wsdf {

struct QueryMapOptions {
  /// The fresh front-end (submaps are forced off: one local map from the first scan of the window).
  FrontEndOptions front_end;
  /// The occupancy grid the features are extracted from (same resolution as the map's submaps).
  OccupancyGridOptions grid;
  /// Verification points: one per square of this size (metres), so the branch-and-bound cost stays bounded.
  double point_spacing_m = 0.10;

  /// The queries for a map made with `map_front_end`: its front-end, its submaps' grid.
  static QueryMapOptions ForMap(const FrontEndOptions& map_front_end, double point_spacing_m);
  std::string Validate() const;
};

/// A query for the Relocaliser.
struct QueryMap {
  ProbabilityGrid grid{0.05, Eigen::Vector2i::Zero(),
                       Eigen::Vector2i::Zero()};  ///< In the query's local frame.
  std::vector<Eigen::Vector2d> points_sensor;     ///< The window's points in the last scan's sensor frame.
  Pose2D T_local_sensor;                          ///< The last scan's sensor pose in the local frame.
  std::size_t scans = 0;                          ///< Scans of the window the front-end accepted.
  std::size_t inserted = 0;                       ///< ... that went into the local map.
};

/// Builds a relocalisation query from the last few seconds of scans: a fresh front-end (no map, no prior
/// pose) tracks the window of scans, the inserted ones are drawn into an occupancy grid, and every point of
/// the window is expressed in the last scan's sensor frame (thinned to one per `point_spacing_m` square).
/// Pure computation: the caller keeps the window (e.g. a ring buffer of the last N scans).
class QueryMapBuilder {
 public:
  struct Scan {
    LaserScan scan;
    std::optional<Pose2D> T_odom_base;
  };

  explicit QueryMapBuilder(const QueryMapOptions& options);

  QueryMap Build(std::span<const Scan> window) const;

 private:
  QueryMapOptions options_;
};

}  // namespace wsdf
