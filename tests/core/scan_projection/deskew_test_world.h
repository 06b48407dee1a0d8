#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/scan_projection/deskew_points.h"
#include "core/scan_projection/timed_point3d.h"

namespace wsdf::test {

/// A robot turning on the spot at `yaw_rate_rad_s`, with T_odom_base = identity at `reference`.
inline MotionModel TurningRobot(SensorTime reference, double yaw_rate_rad_s) {
  return [=](SensorTime t) -> std::optional<Pose2D> {
    return Pose2D(0.0, 0.0, yaw_rate_rad_s * ToSeconds(t - reference));
  };
}

/// Points of the straight wall x_odom = wall_x_m (y from -3 to 3 m), each seen at frame_stamp + i·dt from
/// the turning robot, expressed in the base frame at its own firing time (the skewed measurement).
inline std::vector<TimedPoint3d> WallSeenWhileTurning(const MotionModel& motion, SensorTime frame_stamp,
                                                      double sweep_s, int count, double wall_x_m) {
  std::vector<TimedPoint3d> points;
  for (int i = 0; i < count; ++i) {
    const double f = static_cast<double>(i) / (count - 1);
    const double t_s = f * sweep_s;
    const Pose2D T_odom_base = *motion(frame_stamp + SensorDuration(std::llround(t_s * 1e9)));
    const Eigen::Vector2d p = T_odom_base.inverse() * Eigen::Vector2d(wall_x_m, -3.0 + 6.0 * f);
    points.push_back(
        TimedPoint3d{static_cast<float>(p.x()), static_cast<float>(p.y()), 1.0f, 8, static_cast<float>(t_s)});
  }
  return points;
}

/// Largest |x - wall_x_m| over the points: 0 for a perfectly straight wall where it belongs.
inline double MaxWallDeviation(const std::vector<TimedPoint3d>& points, double wall_x_m) {
  double worst = 0.0;
  for (const TimedPoint3d& p : points) worst = std::max(worst, std::abs(double{p.x_m} - wall_x_m));
  return worst;
}

}  // namespace wsdf::test
