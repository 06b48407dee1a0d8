#pragma once

#include "core/common/pose2d.h"

namespace wsdf {

/// A ground-truth relative pose (Kümmerle et al. 2009): the robot pose at `t2_s` expressed in the robot
/// frame at `t1_s`, i.e. T_1_2 = inv(T_world_1) · T_world_2. `t2_s < t1_s` is allowed.
/// Value type; thread-compatible.
struct Relation {
  double t1_s = 0.0;  ///< Stamp of the first pose, seconds.
  double t2_s = 0.0;  ///< Stamp of the second pose, seconds.
  Pose2D T_1_2;       ///< Metres, radians.
};

}  // namespace wsdf
