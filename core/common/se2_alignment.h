#pragma once

#include <span>

#include <Eigen/Core>

#include "core/common/pose2d.h"

namespace wsdf {

/// The rigid transform T_target_source (rotation and translation, no scale) minimising
/// sum_i |T_target_source * source[i] - target[i]|², in closed form (the 2D case of Kabsch/Umeyama:
/// centre both sets; yaw = atan2(sum of cross products, sum of dot products); translation maps the
/// source centroid onto the target centroid). `source` and `target` must have the same, non-zero size
/// (asserted). With all source points equal the rotation is undetermined and comes out as 0.
/// Pure function.
Pose2D AlignPointSets(std::span<const Eigen::Vector2d> source, std::span<const Eigen::Vector2d> target);

}  // namespace wsdf
