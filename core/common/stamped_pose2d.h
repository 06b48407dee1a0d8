#pragma once

#include "core/common/pose2d.h"

namespace wsdf {

/// A pose with the time it refers to, as in a trajectory file: `pose` is T_world_robot at `stamp_s`.
/// Value type; thread-compatible.
struct StampedPose2D {
  double stamp_s = 0.0;  ///< Seconds (Unix time or the log's own relative time base).
  Pose2D pose;           ///< T_world_robot: metres, radians.
};

}  // namespace wsdf
