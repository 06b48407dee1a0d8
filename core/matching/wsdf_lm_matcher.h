#pragma once

#include <string>
#include <vector>

#include "core/map/wsdf_map.h"
#include "core/matching/levenberg_marquardt_scan_matcher.h"
#include "core/matching/scan_to_map_matcher.h"

namespace wsdf {

struct WsdfLmMatcherOptions {
  /// The finest level; level l has resolution `map.resolution_m · 2^l` and the same K in cells.
  WsdfMapOptions map;
  /// Number of pyramid levels (Hector uses 3: 5, 10, 20 cm).
  int levels = 3;
  LevenbergMarquardtOptions lm;

  std::string Validate() const;
};

/// The paper's front-end: a pyramid of WSDF maps, matched coarse-to-fine by Levenberg–Marquardt.
/// Not thread-safe.
class WsdfLmMatcher final : public ScanToMapMatcher {
 public:
  explicit WsdfLmMatcher(const WsdfLmMatcherOptions& options);

  int levels() const override { return static_cast<int>(levels_.size()); }
  void Insert(std::span<const Eigen::Vector2d> points_sensor, std::span<const double> ranges_m,
              const Pose2D& T_map_sensor) override;
  std::size_t MemoryBytes() const override;

  /// Level 0 is the finest.
  const WsdfMap& level(int index) const { return levels_[static_cast<std::size_t>(index)]; }
  /// For loading a saved map (WsdfMap::RestoreCell).
  WsdfMap& mutable_level(int index) { return levels_[static_cast<std::size_t>(index)]; }
  /// Statistics of the last insertion into the finest level.
  const WsdfIntegrationStats& last_integration() const { return last_integration_; }

 protected:
  ScanMatchResult MatchLevel(int level, std::span<const Eigen::Vector2d> points_sensor,
                             const Pose2D& T_map_sensor_guess, const MatchPrior* prior) const override;
  double LevelCost(int level, std::span<const Eigen::Vector2d> points_sensor,
                   const Pose2D& T_map_sensor) const override;

 private:
  std::vector<WsdfMap> levels_;
  LevenbergMarquardtScanMatcher matcher_;
  RobustLoss loss_;
  WsdfIntegrationStats last_integration_;
  std::vector<Eigen::Vector2d> points_map_;  // scratch
};

}  // namespace wsdf
