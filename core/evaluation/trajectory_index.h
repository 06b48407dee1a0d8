#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/common/stamped_pose2d.h"

namespace wsdf {

/// A trajectory sorted by stamp, for finding the pose nearest to a given time (the association step of
/// the relations metric and of ATE). Immutable after construction; thread-safe for concurrent reads.
class TrajectoryIndex {
 public:
  /// Takes the poses in any order (they are sorted by stamp; equal stamps keep their order).
  explicit TrajectoryIndex(std::vector<StampedPose2D> poses);

  /// Index of the pose whose stamp is nearest `stamp_s`, if it is at most `max_time_difference_s` away;
  /// std::nullopt otherwise (or for a non-finite `stamp_s`). Ties go to the earlier pose.
  std::optional<std::size_t> FindNearest(double stamp_s, double max_time_difference_s) const;

  const StampedPose2D& operator[](std::size_t index) const { return poses_[index]; }
  std::size_t size() const { return poses_.size(); }
  const std::vector<StampedPose2D>& poses() const { return poses_; }

 private:
  std::vector<StampedPose2D> poses_;
};

}  // namespace wsdf
