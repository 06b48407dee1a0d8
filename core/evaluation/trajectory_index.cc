#include "core/evaluation/trajectory_index.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace wsdf {

TrajectoryIndex::TrajectoryIndex(std::vector<StampedPose2D> poses) : poses_(std::move(poses)) {
  std::stable_sort(poses_.begin(), poses_.end(),
                   [](const StampedPose2D& a, const StampedPose2D& b) { return a.stamp_s < b.stamp_s; });
}

std::optional<std::size_t> TrajectoryIndex::FindNearest(double stamp_s, double max_time_difference_s) const {
  if (!std::isfinite(stamp_s) || poses_.empty()) return std::nullopt;
  const auto after = std::lower_bound(poses_.begin(), poses_.end(), stamp_s,
                                      [](const StampedPose2D& pose, double t) { return pose.stamp_s < t; });
  auto best = after;
  if (after == poses_.end() ||
      (after != poses_.begin() && stamp_s - std::prev(after)->stamp_s <= after->stamp_s - stamp_s)) {
    best = std::prev(after);
  }
  if (std::abs(best->stamp_s - stamp_s) > max_time_difference_s) return std::nullopt;
  return static_cast<std::size_t>(std::distance(poses_.begin(), best));
}

}  // namespace wsdf
