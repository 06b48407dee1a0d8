#include "core/matching/scan_to_map_matcher.h"

#include <cassert>

namespace wsdf {

ScanMatchResult ScanToMapMatcher::MatchLevels(std::span<const Eigen::Vector2d> points_sensor,
                                              const Pose2D& initial_T_map_sensor, int coarsest_level,
                                              int finest_level, const MatchPrior* prior) const {
  assert(0 <= finest_level && finest_level <= coarsest_level && coarsest_level < levels());
  ScanMatchResult result;
  result.T_map_sensor = initial_T_map_sensor;
  int iterations = 0;
  for (int level = coarsest_level; level >= finest_level; --level) {
    ScanMatchResult level_result = MatchLevel(level, points_sensor, result.T_map_sensor, prior);
    iterations += level_result.iterations;
    if (level_result.usable() || level == finest_level) result = level_result;
  }
  result.iterations = iterations;
  result.initial_cost = LevelCost(finest_level, points_sensor, initial_T_map_sensor);
  return result;
}

}  // namespace wsdf
