#pragma once

#include <span>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/probability_grid.h"
#include "core/slam/slam_state.h"

namespace wsdf {

/// How well a scan fits a submap's probability grid at a pose: the mean over its points of the highest
/// probability in the 3×3 cells round the point's cell (unknown cells count 0), in [0, 1]. The one-cell
/// tolerance absorbs the offset between where the front-end's own map (WSDF zero crossing, Hector's
/// interpolated grid) puts a wall and the grid's hit cells, so one threshold works for both front-ends. 0 for
/// an empty scan.
double ScanGridScore(const ProbabilityGrid& grid, std::span<const Eigen::Vector2d> points_sensor,
                     const Pose2D& T_grid_sensor);

/// The centre of a saved submap's known cells, in the global frame (its grid origin when it has none).
Eigen::Vector2d SubmapCentreGlobal(const SlamStateSubmap& submap);

}  // namespace wsdf
