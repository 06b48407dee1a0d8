#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/common/laser_scan.h"
#include "core/common/sensor_time.h"
#include "core/scan_projection/deskew_points.h"
#include "core/scan_projection/scan_projection_options.h"
#include "core/scan_projection/timed_point3d.h"

namespace wsdf {

/// Counters of one ScanProjector::Project() call. Every input point is counted in exactly one of
/// non_finite, dropped_by_ring, dropped_by_band, dropped_without_pose, dropped_by_range, binned.
struct ScanProjectionStats {
  std::uint64_t points_in = 0;             ///< Points given.
  std::uint64_t non_finite = 0;            ///< NaN/inf coordinates.
  std::uint64_t dropped_by_ring = 0;       ///< Ring not selected (ring selection mode).
  std::uint64_t dropped_by_band = 0;       ///< Outside [z_min_m, z_max_m] in the base frame (height band).
  std::uint64_t dropped_without_pose = 0;  ///< No pose at their time and drop_points_without_pose set.
  std::uint64_t dropped_by_range = 0;      ///< Horizontal range outside [min_range_m, max_range_m).
  std::uint64_t binned = 0;                ///< Points that went into a bin (the nearest per bin is kept).
  std::uint64_t deskewed = 0;              ///< Points motion-compensated.
  std::uint64_t without_pose_kept = 0;     ///< No pose at their time; used as measured.
  bool reference_pose_missing = false;     ///< The motion model had no pose at the reference time.
  std::uint64_t bins_filled = 0;           ///< Bins with a return.
};

/// Turns one 3D LiDAR frame into a planar LaserScan in the BASE frame: selects points (ring selection or
/// height band), moves them to the base frame with the mount (T_base_sensor), de-skews them to the
/// reference time when a motion model is given, and keeps the nearest horizontal range per angular bin.
///
/// Reference time (the scan's stamp): the time of the frame's LAST point, frame_stamp + the largest finite
/// time offset, so the scan is as fresh as the data. Output: angle_min_rad = -π, angle_increment_rad =
/// 2π/beams, range_max_m = options.max_range_m; empty bins hold range_max_m (ScanFilter's "no return").
/// Ranges are horizontal distances from the base origin, metres. Pure; Project() is const and thread-safe.
class ScanProjector {
 public:
  /// `options` must be valid (asserted).
  explicit ScanProjector(const ScanProjectionOptions& options);

  /// Projects `points_sensor` (sensor frame; time offsets relative to `frame_stamp`, seconds).
  /// `T_odom_base_at` may be null (no de-skew). `stats` may be null.
  LaserScan Project(std::span<const TimedPoint3d> points_sensor, SensorTime frame_stamp,
                    const MotionModel* T_odom_base_at, ScanProjectionStats* stats) const;

  const ScanProjectionOptions& options() const { return options_; }

 private:
  bool Selected(const TimedPoint3d& point_sensor, ScanProjectionStats* stats) const;
  void SelectAndTransform(std::span<const TimedPoint3d> points_sensor, std::vector<TimedPoint3d>* out,
                          ScanProjectionStats* stats) const;
  void Bin(const std::vector<TimedPoint3d>& points_base, LaserScan* scan, ScanProjectionStats* stats) const;

  ScanProjectionOptions options_;
  std::uint64_t ring_mask_ = 0;
  Eigen::Matrix3f R_base_sensor_;
  Eigen::Vector3f t_base_sensor_m_;
};

}  // namespace wsdf
