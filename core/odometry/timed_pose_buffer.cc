#include "core/odometry/timed_pose_buffer.h"

#include <algorithm>
#include <cassert>

namespace wsdf::odometry {

TimedPoseBuffer::TimedPoseBuffer(std::size_t capacity) : capacity_(capacity) { assert(capacity_ >= 2); }

bool TimedPoseBuffer::Push(SensorTime stamp, const Pose2D& pose) {
  if (!poses_.empty() && stamp <= poses_.back().stamp) return false;
  poses_.push_back(TimedPose{stamp, pose});
  if (poses_.size() > capacity_) poses_.pop_front();
  return true;
}

std::optional<Pose2D> TimedPoseBuffer::PoseAt(SensorTime stamp) const {
  if (poses_.empty() || stamp < poses_.front().stamp || stamp > poses_.back().stamp) return std::nullopt;
  // First pose with a stamp >= `stamp`; exists because stamp <= newest.
  const auto after = std::lower_bound(poses_.begin(), poses_.end(), stamp,
                                      [](const TimedPose& p, SensorTime t) { return p.stamp < t; });
  if (after->stamp == stamp) return after->pose;
  const auto before = std::prev(after);
  const double fraction = ToSeconds(stamp - before->stamp) / ToSeconds(after->stamp - before->stamp);
  return Interpolate(before->pose, after->pose, fraction);
}

}  // namespace wsdf::odometry
