#include "core/common/se2_alignment.h"

#include <cassert>
#include <cmath>

namespace wsdf {
namespace {

Eigen::Vector2d Centroid(std::span<const Eigen::Vector2d> points) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& point : points) sum += point;
  return sum / static_cast<double>(points.size());
}

}  // namespace

Pose2D AlignPointSets(std::span<const Eigen::Vector2d> source, std::span<const Eigen::Vector2d> target) {
  assert(source.size() == target.size() && !source.empty());
  const Eigen::Vector2d source_centroid = Centroid(source);
  const Eigen::Vector2d target_centroid = Centroid(target);
  // For R(yaw), sum_i b_i . R a_i = cos(yaw) * sum(a . b) + sin(yaw) * sum(a x b), maximised at
  // yaw = atan2(sum(a x b), sum(a . b)) (a, b: centred source and target points).
  double dot_sum = 0.0, cross_sum = 0.0;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector2d a = source[i] - source_centroid;
    const Eigen::Vector2d b = target[i] - target_centroid;
    dot_sum += a.dot(b);
    cross_sum += a.x() * b.y() - a.y() * b.x();
  }
  const double yaw_rad = std::atan2(cross_sum, dot_sum);
  const Pose2D rotation(0.0, 0.0, yaw_rad);
  return Pose2D(target_centroid - rotation * source_centroid, yaw_rad);
}

}  // namespace wsdf
