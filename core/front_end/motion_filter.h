#pragma once

#include <optional>
#include <string>

#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"

namespace wsdf {

struct MotionFilterOptions {
  /// Insert a scan when the robot has moved at least this far since the last inserted scan, metres.
  double min_distance_m = 0.2;
  /// ... or turned at least this much, radians.
  double min_angle_rad = 0.0872664626;  // 5°
  /// ... or this much time has passed, seconds (0 disables the time criterion).
  double max_interval_s = 5.0;

  std::string Validate() const;
};

/// Decides which scans are inserted into the map: the first one, then whenever the pose has moved by
/// the distance or angle threshold, or the time threshold has passed, since the last inserted one.
/// Not thread-safe.
class MotionFilter {
 public:
  explicit MotionFilter(const MotionFilterOptions& options) : options_(options) {}

  /// True if the scan at `stamp` with pose `T_map_base` is to be inserted; then it becomes the reference.
  bool ShouldInsert(SensorTime stamp, const Pose2D& T_map_base);

 private:
  MotionFilterOptions options_;
  std::optional<SensorTime> last_stamp_;
  Pose2D last_pose_;
};

}  // namespace wsdf
