#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"

namespace wsdf::testing {

/// A test world of line segments (walls), ray-cast into laser scans. Header-only test utility.
class SyntheticWorld {
 public:
  struct Segment {
    Eigen::Vector2d a, b;
  };

  /// A 12 m × 8 m room (corners (-4,-3) .. (8,5)) with a pillar and an alcove, so that no pose is ambiguous.
  static SyntheticWorld Room() {
    SyntheticWorld world;
    world.AddPolygon({{-4, -3}, {8, -3}, {8, 1}, {9.5, 1}, {9.5, 3}, {8, 3}, {8, 5}, {-4, 5}});
    world.AddPolygon({{2, 1}, {3, 1}, {3, 1.6}, {2, 1.6}});
    world.AddPolygon({{-2, -1.5}, {-1.2, -1.5}, {-1.2, -0.5}});
    return world;
  }

  void AddPolygon(const std::vector<Eigen::Vector2d>& corners) {
    for (std::size_t i = 0; i < corners.size(); ++i)
      segments_.push_back({corners[i], corners[(i + 1) % corners.size()]});
  }

  /// Distance along the ray from `origin` in `direction` (unit) to the nearest wall; +inf if none.
  double CastRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : segments_) {
      const Eigen::Vector2d e = s.b - s.a;
      const double denom = direction.x() * e.y() - direction.y() * e.x();
      if (std::abs(denom) < 1e-12) continue;
      const Eigen::Vector2d w = s.a - origin;
      const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
      const double u = (w.x() * direction.y() - w.y() * direction.x()) / denom;
      if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    return best;
  }

  /// A scan of `beams` beams over 360° (or `fov_rad`) from the sensor pose `T_world_sensor`.
  LaserScan Scan(const Pose2D& T_world_sensor, int beams = 360, double fov_rad = 2.0 * std::numbers::pi,
                 double max_range_m = 30.0) const {
    LaserScan scan;
    scan.angle_min_rad = -fov_rad / 2.0;
    scan.angle_increment_rad = fov_rad / beams;
    scan.range_max_m = max_range_m;
    for (int i = 0; i < beams; ++i) {
      const double angle = T_world_sensor.yaw() + scan.angle_min_rad + i * scan.angle_increment_rad;
      const double range =
          CastRay(T_world_sensor.translation(), Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      scan.ranges_m.push_back(static_cast<float>(std::min(range, max_range_m)));
    }
    return scan;
  }

 private:
  std::vector<Segment> segments_;
};

}  // namespace wsdf::testing
