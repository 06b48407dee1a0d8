#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"

namespace wsdf::odometry {

/// A pose stamped with sensor time.
struct TimedPose {
  SensorTime stamp{};
  Pose2D pose;  ///< T_odom_base at `stamp`.
};

/// A bounded, strictly time-ordered buffer of poses that answers queries at any time inside its span by
/// linear interpolation (yaw the short way round). When full, the oldest pose is dropped.
/// Not thread-safe.
class TimedPoseBuffer {
 public:
  /// `capacity` >= 2 (asserted).
  explicit TimedPoseBuffer(std::size_t capacity);

  /// Appends a pose; false (and nothing stored) unless `stamp` is later than the newest stored stamp.
  bool Push(SensorTime stamp, const Pose2D& pose);

  /// The pose at `stamp`, interpolated; nullopt outside [oldest, newest].
  std::optional<Pose2D> PoseAt(SensorTime stamp) const;

  bool empty() const { return poses_.empty(); }
  std::size_t size() const { return poses_.size(); }
  /// Precondition: !empty().
  const TimedPose& oldest() const { return poses_.front(); }
  /// Precondition: !empty().
  const TimedPose& newest() const { return poses_.back(); }

 private:
  std::size_t capacity_;
  std::deque<TimedPose> poses_;
};

}  // namespace wsdf::odometry
