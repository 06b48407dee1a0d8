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

ScanMatchResult HectorGnMatcher::MatchLevels(std::span<const Eigen::Vector2d> points_sensor,
                                             const Pose2D& initial_T_map_sensor, int coarsest_level,
                                             int finest_level) const {
  assert(0 <= finest_level && finest_level <= coarsest_level && coarsest_level < levels());
  ScanMatchResult result;
  result.T_map_sensor = initial_T_map_sensor;
  int iterations = 0;
  for (int l = coarsest_level; l >= finest_level; --l) {
    const int budget = l == 0 ? gn_options_.fine_iterations : gn_options_.coarse_iterations;
    result = matcher_.Match(levels_[static_cast<std::size_t>(l)], points_sensor, result.T_map_sensor, budget);
    iterations += result.iterations;
  }
  result.iterations = iterations;
  result.initial_cost = ScanCost(levels_[static_cast<std::size_t>(finest_level)], points_sensor,
                                 initial_T_map_sensor, RobustLoss{});
  return result;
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
