#include "core/matching/hector_gn_matcher.h"

#include <cassert>
#include <cmath>

#include "core/map/map_pyramid.h"
#include "core/matching/scan_normal_equations.h"

namespace wsdf {

std::string HectorGnMatcherOptions::Validate() const {
  if (levels < 1 || levels > 6) return "hector_gn.levels must be in [1, 6]";
  if (std::string error = map.Validate(); !error.empty()) return error;
  return gn.Validate();
}

HectorGnMatcher::HectorGnMatcher(const HectorGnMatcherOptions& options)
    : levels_(MakeMapPyramid<OccupancyGrid>(options.map, options.levels)),
      matcher_(options.gn),
      gn_options_(options.gn) {
  assert(options.Validate().empty());
}

ScanMatchResult HectorGnMatcher::MatchLevel(int level, std::span<const Eigen::Vector2d> points_sensor,
                                            const Pose2D& T_map_sensor_guess, const MatchPrior* prior) const {
  const int budget = level == 0 ? gn_options_.fine_iterations : gn_options_.coarse_iterations;
  return matcher_.Match(levels_[static_cast<std::size_t>(level)], points_sensor, T_map_sensor_guess, budget,
                        prior);
}

double HectorGnMatcher::LevelCost(int level, std::span<const Eigen::Vector2d> points_sensor,
                                  const Pose2D& T_map_sensor) const {
  return ScanCost(levels_[static_cast<std::size_t>(level)], points_sensor, T_map_sensor, RobustLoss{});
}

void HectorGnMatcher::Insert(std::span<const Eigen::Vector2d> points_sensor,
                             std::span<const double> /*ranges_m*/, const Pose2D& T_map_sensor) {
  TransformPoints(points_sensor, T_map_sensor, &points_map_);
  for (OccupancyGrid& level : levels_) level.Insert(points_map_, T_map_sensor.translation());
}

std::size_t HectorGnMatcher::MemoryBytes() const {
  std::size_t bytes = 0;
  for (const OccupancyGrid& level : levels_) bytes += level.MemoryBytes();
  return bytes;
}

}  // namespace wsdf
