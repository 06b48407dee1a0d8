#include "core/submaps/composite_map_image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace wsdf {
namespace {

/// Sub-sample offsets inside a cell, in cells: a rotated grid leaves no holes at the same resolution.
constexpr std::array<double, 2> kSubSamples = {0.25, 0.75};

template <typename Visitor>
void ForEachSample(const PlacedGrid& placed, Visitor&& visit) {
  const double resolution_m = placed.grid->geometry().resolution_m();
  placed.grid->cells().ForEachCell([&](const Eigen::Vector2i& index, const OccupancyCell& cell) {
    if (!cell.known()) return;
    for (const double sx : kSubSamples) {
      for (const double sy : kSubSamples) {
        const Eigen::Vector2d point(resolution_m * (index.x() + sx), resolution_m * (index.y() + sy));
        visit(placed.T_global_grid * point, cell.log_odds);
      }
    }
  });
}

}  // namespace

MapImage RenderCompositeMapImage(std::span<const PlacedGrid> grids, double resolution_m,
                                 const MapImageOptions& options) {
  MapImage image;
  image.resolution_m = resolution_m;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(std::numeric_limits<double>::lowest());
  for (const PlacedGrid& placed : grids) {
    ForEachSample(placed, [&](const Eigen::Vector2d& p, float) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    });
  }
  if (!(lo.x() <= hi.x())) {
    image.width = image.height = 1;
    image.pixels.assign(1, MapImage::kUnknown);
    return image;
  }
  const Eigen::Vector2i lo_cell((lo / resolution_m).array().floor().cast<int>() - options.border_pixels);
  const Eigen::Vector2i hi_cell((hi / resolution_m).array().floor().cast<int>() + options.border_pixels);
  image.width = hi_cell.x() - lo_cell.x() + 1;
  image.height = hi_cell.y() - lo_cell.y() + 1;
  image.origin_m = lo_cell.cast<double>() * resolution_m;
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  std::vector<float> log_odds(pixels, 0.0f);
  std::vector<std::uint8_t> samples(pixels, 0);
  for (const PlacedGrid& placed : grids) {
    ForEachSample(placed, [&](const Eigen::Vector2d& p, float cell_log_odds) {
      const Eigen::Vector2i cell = (p / resolution_m).array().floor().cast<int>();
      const auto row = static_cast<std::size_t>(hi_cell.y() - cell.y());
      const auto column = static_cast<std::size_t>(cell.x() - lo_cell.x());
      const std::size_t i = row * static_cast<std::size_t>(image.width) + column;
      // Each cell gives 4 sub-samples: a quarter of its log-odds each.
      log_odds[i] += 0.25f * cell_log_odds;
      samples[i] = 1;
    });
  }
  image.pixels.assign(pixels, MapImage::kUnknown);
  for (std::size_t i = 0; i < pixels; ++i) {
    if (samples[i] == 0) continue;
    const double p = 1.0 - 1.0 / (1.0 + std::exp(double{log_odds[i]}));
    image.pixels[i] = p > options.occupied_threshold ? MapImage::kOccupied
                      : p < options.free_threshold   ? MapImage::kFree
                                                     : MapImage::kUnknown;
  }
  return image;
}

}  // namespace wsdf
