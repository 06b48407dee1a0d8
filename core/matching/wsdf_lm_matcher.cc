#include "core/matching/wsdf_lm_matcher.h"

#include <cassert>
#include <cmath>

#include "core/map/map_pyramid.h"
#include "core/matching/scan_normal_equations.h"

namespace wsdf {

std::string WsdfLmMatcherOptions::Validate() const {
  if (levels < 1 || levels > 6) return "wsdf_lm.levels must be in [1, 6]";
  if (std::string error = map.Validate(); !error.empty()) return error;
  return lm.Validate();
}

WsdfLmMatcher::WsdfLmMatcher(const WsdfLmMatcherOptions& options)
    : levels_(MakeMapPyramid<WsdfMap>(options.map, options.levels)),
      matcher_(options.lm),
      loss_(options.lm.loss) {
  assert(options.Validate().empty());
}

ScanMatchResult WsdfLmMatcher::MatchLevels(std::span<const Eigen::Vector2d> points_sensor,
                                           const Pose2D& initial_T_map_sensor, int coarsest_level,
                                           int finest_level) const {
  assert(0 <= finest_level && finest_level <= coarsest_level && coarsest_level < levels());
  ScanMatchResult result;
  result.T_map_sensor = initial_T_map_sensor;
  int iterations = 0;
  for (int l = coarsest_level; l >= finest_level; --l) {
    const ScanMatchResult level_result =
        matcher_.Match(levels_[static_cast<std::size_t>(l)], points_sensor, result.T_map_sensor);
    iterations += level_result.iterations;
    // A coarse level that cannot match (too little map yet) leaves the guess to the finer levels.
    if (level_result.usable() || l == finest_level) result = level_result;
  }
  result.iterations = iterations;
  result.initial_cost =
      ScanCost(levels_[static_cast<std::size_t>(finest_level)], points_sensor, initial_T_map_sensor, loss_);
  return result;
}

void WsdfLmMatcher::Insert(std::span<const Eigen::Vector2d> points_sensor, std::span<const double> ranges_m,
                           const Pose2D& T_map_sensor) {
  TransformPoints(points_sensor, T_map_sensor, &points_map_);
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    const WsdfIntegrationStats stats =
        levels_[l].Integrate(points_map_, ranges_m, T_map_sensor.translation());
    if (l == 0) last_integration_ = stats;
  }
}

std::size_t WsdfLmMatcher::MemoryBytes() const {
  std::size_t bytes = 0;
  for (const WsdfMap& level : levels_) bytes += level.MemoryBytes();
  return bytes;
}

}  // namespace wsdf
