#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/map/occupancy_grid.h"

namespace wsdf {

/// A grey occupancy picture of a map in ROS map_server conventions: row 0 is the top (largest y),
/// 0 = occupied, 254 = free, 205 = unknown. `origin_m` is the map position of the lower-left corner of
/// the bottom-left pixel.
struct MapImage {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  std::vector<std::uint8_t> pixels;  ///< width × height, row-major.

  static constexpr std::uint8_t kOccupied = 0;
  static constexpr std::uint8_t kFree = 254;
  static constexpr std::uint8_t kUnknown = 205;
};

/// The same picture in colour (RGB, 3 bytes per pixel), e.g. with the trajectory drawn on it.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

struct MapImageOptions {
  /// Cells with occupancy probability above this are drawn occupied (map_server's occupied_thresh).
  double occupied_threshold = 0.65;
  /// ... and below this free (map_server's free_thresh).
  double free_threshold = 0.196;
  /// Empty cells added around the known area, pixels.
  int border_pixels = 10;
};

/// Renders the known part of an occupancy grid. An empty grid gives a 1×1 unknown image.
MapImage RenderMapImage(const OccupancyGrid& grid, const MapImageOptions& options);

/// The map image in colour with the trajectory (robot positions in the map frame) drawn as a red polyline,
/// its start green and its end blue.
RgbImage DrawTrajectory(const MapImage& map, std::span<const Pose2D> trajectory);

}  // namespace wsdf
