#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/scan_projection/timed_point3d.h"

namespace wsdf {

/// The robot's motion: T_odom_base at a time, nullopt when unknown (e.g. OdometryIntegrator::PoseAt).
using MotionModel = std::function<std::optional<Pose2D>(SensorTime)>;

/// Options of DeskewPoints().
struct DeskewOptions {
  /// Points whose firing time has no pose: true = dropped, false = kept as measured (not de-skewed).
  bool drop_points_without_pose = false;
  /// The motion model is queried at most every this many seconds across the sweep and the pose is
  /// interpolated linearly in between (0 = query at every point's own time). 1 ms at 3 rad/s interpolates a
  /// 3 mrad arc, whose chord error is below 1e-6 of the range.
  double pose_sample_interval_s = 0.001;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Counters of one DeskewPoints() call.
struct DeskewStats {
  std::uint64_t points_in = 0;             ///< Points given.
  std::uint64_t deskewed = 0;              ///< Points moved to the reference time.
  std::uint64_t without_pose_kept = 0;     ///< No pose at their time (or at the reference); kept as measured.
  std::uint64_t without_pose_dropped = 0;  ///< No pose at their time (or at the reference); removed.
  std::uint64_t non_finite_time = 0;       ///< NaN/inf or negative time offsets; treated as without pose.
  bool reference_pose_missing = false;     ///< The motion model had no pose at `reference_time`.
};

/// Motion compensation of one LiDAR sweep: every point p (base frame, fired at frame_stamp + time_offset_s)
/// is re-expressed in the base frame at `reference_time`: p_ref = T_ref⁻¹ · T_point · p, with
/// T = T_odom_base from `T_odom_base_at` (planar: x, y are moved, z is kept). Points are modified in place;
/// dropped ones are erased (order kept). Pure; thread-safe if the motion model is. Precondition:
/// options.Validate() empty (asserted).
DeskewStats DeskewPoints(std::vector<TimedPoint3d>* points_base, SensorTime frame_stamp,
                         SensorTime reference_time, const MotionModel& T_odom_base_at,
                         const DeskewOptions& options);

}  // namespace wsdf
