#include "core/map/map_image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace wsdf {
namespace {

struct Pixel {
  int column = 0;
  int row = 0;
};

Pixel PixelOf(const MapImage& map, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2d local = (point_m - map.origin_m) / map.resolution_m;
  return {static_cast<int>(std::floor(local.x())), map.height - 1 - static_cast<int>(std::floor(local.y()))};
}

void Paint(RgbImage* image, Pixel p, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  if (p.column < 0 || p.row < 0 || p.column >= image->width || p.row >= image->height) return;
  const std::size_t i = 3 * (static_cast<std::size_t>(p.row) * static_cast<std::size_t>(image->width) +
                             static_cast<std::size_t>(p.column));
  image->rgb[i] = r;
  image->rgb[i + 1] = g;
  image->rgb[i + 2] = b;
}

void PaintLine(RgbImage* image, Pixel from, Pixel to) {
  const int steps = std::max({std::abs(to.column - from.column), std::abs(to.row - from.row), 1});
  for (int s = 0; s <= steps; ++s) {
    const double f = static_cast<double>(s) / steps;
    Paint(image,
          {static_cast<int>(std::lround(from.column + f * (to.column - from.column))),
           static_cast<int>(std::lround(from.row + f * (to.row - from.row)))},
          220, 30, 30);
  }
}

void PaintDot(RgbImage* image, Pixel centre, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) Paint(image, {centre.column + dx, centre.row + dy}, r, g, b);
  }
}

}  // namespace

MapImage RenderMapImage(const OccupancyGrid& grid, const MapImageOptions& options) {
  MapImage image;
  image.resolution_m = grid.geometry().resolution_m();
  Eigen::Vector2i min_cell, max_cell;
  if (!grid.cells().Bounds(&min_cell, &max_cell)) {
    image.width = image.height = 1;
    image.pixels.assign(1, MapImage::kUnknown);
    return image;
  }
  // Shrink the tile bounds to the cells actually observed.
  Eigen::Vector2i lo = max_cell, hi = min_cell;
  grid.cells().ForEachCell([&](const Eigen::Vector2i& index, const OccupancyCell& cell) {
    if (!cell.known()) return;
    lo = lo.cwiseMin(index);
    hi = hi.cwiseMax(index);
  });
  lo -= Eigen::Vector2i::Constant(options.border_pixels);
  hi += Eigen::Vector2i::Constant(options.border_pixels);
  image.width = hi.x() - lo.x() + 1;
  image.height = hi.y() - lo.y() + 1;
  image.origin_m = lo.cast<double>() * image.resolution_m;
  image.pixels.assign(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height),
                      MapImage::kUnknown);
  grid.cells().ForEachCell([&](const Eigen::Vector2i& index, const OccupancyCell& cell) {
    if (!cell.known() || index.x() < lo.x() || index.y() < lo.y() || index.x() > hi.x() || index.y() > hi.y())
      return;
    const double p = grid.Probability(index);
    const std::uint8_t value = p > options.occupied_threshold ? MapImage::kOccupied
                               : p < options.free_threshold   ? MapImage::kFree
                                                              : MapImage::kUnknown;
    const auto row = static_cast<std::size_t>(hi.y() - index.y());
    const auto column = static_cast<std::size_t>(index.x() - lo.x());
    image.pixels[row * static_cast<std::size_t>(image.width) + column] = value;
  });
  return image;
}

RgbImage DrawTrajectory(const MapImage& map, std::span<const Pose2D> trajectory) {
  RgbImage image{map.width, map.height, {}};
  image.rgb.reserve(map.pixels.size() * 3);
  for (const std::uint8_t grey : map.pixels) image.rgb.insert(image.rgb.end(), {grey, grey, grey});
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    PaintLine(&image, PixelOf(map, trajectory[i - 1].translation()),
              PixelOf(map, trajectory[i].translation()));
  }
  if (!trajectory.empty()) {
    PaintDot(&image, PixelOf(map, trajectory.front().translation()), 30, 180, 30);
    PaintDot(&image, PixelOf(map, trajectory.back().translation()), 30, 30, 220);
  }
  return image;
}

}  // namespace wsdf
