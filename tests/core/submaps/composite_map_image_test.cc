#include "core/submaps/composite_map_image.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

/// A grid that saw a wall along x = 2 m from the origin (rays from the origin to the wall).
OccupancyGrid WallGrid() {
  OccupancyGridOptions options;
  options.resolution_m = 0.05;
  OccupancyGrid grid(options);
  std::vector<Eigen::Vector2d> points;
  for (double y = -1.0; y <= 1.0; y += 0.02) points.emplace_back(2.0, y);
  for (int i = 0; i < 6; ++i) grid.Insert(points, Eigen::Vector2d::Zero());
  return grid;
}

long Count(const MapImage& image, std::uint8_t value) {
  return std::count(image.pixels.begin(), image.pixels.end(), value);
}

/// The map position of the centre of the pixel at (column, row).
Eigen::Vector2d PixelCentre(const MapImage& image, int column, int row) {
  return image.origin_m + image.resolution_m * Eigen::Vector2d(column + 0.5, image.height - 1 - row + 0.5);
}

TEST(CompositeMapImageTest, OneGridAtIdentityDrawsWhatRenderMapImageDraws) {
  const OccupancyGrid grid = WallGrid();
  const MapImage direct = RenderMapImage(grid, MapImageOptions{});
  const PlacedGrid placed{&grid, Pose2D()};
  const MapImage composite = RenderCompositeMapImage(std::span(&placed, 1), 0.05, MapImageOptions{});
  EXPECT_EQ(composite.width, direct.width);
  EXPECT_EQ(composite.height, direct.height);
  EXPECT_EQ(composite.pixels, direct.pixels);
  EXPECT_GT(Count(composite, MapImage::kOccupied), 30);
  EXPECT_GT(Count(composite, MapImage::kFree), 500);  // the 2 m × 2 m wedge the rays crossed: ~800
}

TEST(CompositeMapImageTest, AGridIsDrawnAtItsGlobalPose) {
  const OccupancyGrid grid = WallGrid();
  // Rotated by 90 degrees and shifted: the wall x = 2 becomes y = 2 + 10 = 12, for x in 4 ± 1.
  const PlacedGrid placed{&grid, Pose2D(5.0, 10.0, std::numbers::pi / 2)};
  const MapImage image = RenderCompositeMapImage(std::span(&placed, 1), 0.05, MapImageOptions{});
  int occupied = 0;
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      if (image.pixels[static_cast<std::size_t>(row * image.width + column)] != MapImage::kOccupied) continue;
      const Eigen::Vector2d p = PixelCentre(image, column, row);
      EXPECT_NEAR(p.y(), 12.0, 0.1);
      EXPECT_NEAR(p.x(), 5.0, 1.1);
      ++occupied;
    }
  }
  EXPECT_GT(occupied, 30);
}

TEST(CompositeMapImageTest, OverlappingGridsAddTheirEvidenceAndNoGridIsUnknown) {
  const OccupancyGrid grid = WallGrid();
  const std::vector<PlacedGrid> twice = {{&grid, Pose2D()}, {&grid, Pose2D()}};
  const MapImage image = RenderCompositeMapImage(twice, 0.05, MapImageOptions{});
  const PlacedGrid once{&grid, Pose2D()};
  EXPECT_GE(
      Count(image, MapImage::kOccupied),
      Count(RenderCompositeMapImage(std::span(&once, 1), 0.05, MapImageOptions{}), MapImage::kOccupied));
  const MapImage empty = RenderCompositeMapImage({}, 0.05, MapImageOptions{});
  EXPECT_EQ(empty.width, 1);
  EXPECT_EQ(empty.pixels, std::vector<std::uint8_t>{MapImage::kUnknown});
}

}  // namespace
}  // namespace wsdf
