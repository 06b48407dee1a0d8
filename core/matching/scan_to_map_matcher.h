#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/match_prior.h"
#include "core/matching/scan_match_result.h"

namespace wsdf {

/// A map pyramid with its scan matcher: the part of the front-end that differs between the WSDF +
/// Levenberg–Marquardt pipeline and the Hector (occupancy + Gauss–Newton) baseline. Not thread-safe.
class ScanToMapMatcher {
 public:
  virtual ~ScanToMapMatcher() = default;

  /// Number of pyramid levels; level 0 is the finest.
  virtual int levels() const = 0;
  /// Matches sensor-frame points from `initial_T_map_sensor` over levels `coarsest_level` down to
  /// `finest_level` (inclusive, coarse to fine), each level starting from the one above's pose; a coarse
  /// level that cannot match (too few points in its map yet) leaves the guess to the finer levels. Costs in
  /// the result are those of `finest_level`; `iterations` is the sum over the levels. The one coarse-to-fine
  /// loop of both pipelines: they differ only in MatchLevel and LevelCost.
  /// `prior` (if any) is added to every level's cost (MatchPrior).
  ScanMatchResult MatchLevels(std::span<const Eigen::Vector2d> points_sensor,
                              const Pose2D& initial_T_map_sensor, int coarsest_level, int finest_level,
                              const MatchPrior* prior = nullptr) const;
  /// Matches over the whole pyramid.
  ScanMatchResult Match(std::span<const Eigen::Vector2d> points_sensor,
                        const Pose2D& initial_T_map_sensor) const {
    return MatchLevels(points_sensor, initial_T_map_sensor, levels() - 1, 0);
  }
  /// Inserts sensor-frame points (with their measured ranges) seen from `T_map_sensor` into every level.
  virtual void Insert(std::span<const Eigen::Vector2d> points_sensor, std::span<const double> ranges_m,
                      const Pose2D& T_map_sensor) = 0;
  /// Bytes held by all levels of the map.
  virtual std::size_t MemoryBytes() const = 0;

 protected:
  /// One level's match from `T_map_sensor_guess`.
  virtual ScanMatchResult MatchLevel(int level, std::span<const Eigen::Vector2d> points_sensor,
                                     const Pose2D& T_map_sensor_guess, const MatchPrior* prior) const = 0;
  /// The matcher's cost of the points at `T_map_sensor` on one level.
  virtual double LevelCost(int level, std::span<const Eigen::Vector2d> points_sensor,
                           const Pose2D& T_map_sensor) const = 0;
};

/// Transforms sensor-frame points into the map frame.
inline void TransformPoints(std::span<const Eigen::Vector2d> points_sensor, const Pose2D& T_map_sensor,
                            std::vector<Eigen::Vector2d>* points_map) {
  points_map->resize(points_sensor.size());
  const Eigen::Matrix2d rotation = T_map_sensor.rotation();
  for (std::size_t i = 0; i < points_sensor.size(); ++i) {
    (*points_map)[i] = rotation * points_sensor[i] + T_map_sensor.translation();
  }
}

}  // namespace wsdf
