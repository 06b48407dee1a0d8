#pragma once

#include <cstddef>
#include <vector>

#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/odometry/body_velocity.h"

namespace wsdf::synth {

/// One odometry pose of the log: T_odom_base at a time.
struct StampedOdometry {
  SensorTime stamp{};
  Pose2D T_odom_base;
};

/// A continuous motion through a log's odometry poses: between consecutive poses the robot moves along the
/// circular arc with constant forward speed and yaw rate that ends at the next pose's heading and covers
/// the chord between them (the lateral part of a step, if any, is not representable by a no-slip base and is
/// folded into the arc). Before the first / after the last pose it stands still. Intervals whose stamps do
/// not increase are skipped (counted). Value type; thread-compatible.
class CarmenMotionProfile {
 public:
  explicit CarmenMotionProfile(const std::vector<StampedOdometry>& poses);

  /// Forward speed (m/s) and yaw rate (rad/s) at `t`.
  odometry::BodyVelocity VelocityAt(SensorTime t) const;
  /// T_odom_base at `t` along the arcs (clamped to the first / last pose).
  Pose2D PoseAt(SensorTime t) const;
  /// Signed distance travelled by the base origin and yaw turned since the first pose, at `t`.
  double DistanceAt(SensorTime t) const;
  double YawTravelAt(SensorTime t) const;

  bool empty() const { return segments_.empty(); }
  SensorTime start() const { return start_; }
  SensorTime end() const { return end_; }
  std::size_t skipped_intervals() const { return skipped_; }

 private:
  struct Segment {
    SensorTime start{};
    double duration_s = 0.0;
    Pose2D T_odom_start;
    odometry::BodyVelocity velocity;
    double distance_before_m = 0.0;
    double yaw_before_rad = 0.0;
  };
  /// The segment containing `t` and the time into it (clamped to [0, duration]).
  const Segment* Find(SensorTime t, double* tau_s) const;

  std::vector<Segment> segments_;
  SensorTime start_{};
  SensorTime end_{};
  std::size_t skipped_ = 0;
};

}  // namespace wsdf::synth
