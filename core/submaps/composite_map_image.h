#pragma once

#include <span>

#include "core/common/pose2d.h"
#include "core/map/map_image.h"
#include "core/map/occupancy_grid.h"

namespace wsdf {

/// One occupancy grid (a submap's, or one of recent scans) placed in the global frame: a point p in the
/// grid's own frame is at T_global_grid · p.
struct PlacedGrid {
  const OccupancyGrid* grid = nullptr;
  Pose2D T_global_grid;
};

/// Renders several occupancy grids at their (optimised) global poses into one picture of `resolution_m`:
/// every observed cell is resampled (2×2 sub-samples) into the global pixels, whose log-odds add up, then
/// thresholded as RenderMapImage() does. This is how a SLAM map is drawn from its submaps without keeping
/// the scans. No grid (or no observed cell) gives a 1×1 unknown image. Pure.
MapImage RenderCompositeMapImage(std::span<const PlacedGrid> grids, double resolution_m,
                                 const MapImageOptions& options);

}  // namespace wsdf
