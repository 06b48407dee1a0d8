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

ScanMatchResult WsdfLmMatcher::MatchLevel(int level, std::span<const Eigen::Vector2d> points_sensor,
                                          const Pose2D& T_map_sensor_guess, const MatchPrior* prior) const {
  return matcher_.Match(levels_[static_cast<std::size_t>(level)], points_sensor, T_map_sensor_guess, prior);
}

double WsdfLmMatcher::LevelCost(int level, std::span<const Eigen::Vector2d> points_sensor,
                                const Pose2D& T_map_sensor) const {
  return ScanCost(levels_[static_cast<std::size_t>(level)], points_sensor, T_map_sensor, loss_);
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
