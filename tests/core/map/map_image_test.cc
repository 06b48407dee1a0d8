#include "core/map/map_image.h"

#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(MapImage, RendersOccupiedFreeAndUnknownInMapServerConvention) {
  OccupancyGrid grid(OccupancyGridOptions{});
  std::vector<Eigen::Vector2d> points = {{1.0, 0.0}};
  for (int i = 0; i < 5; ++i) grid.Insert(points, Eigen::Vector2d(0.0, 0.0));
  MapImageOptions options;
  options.border_pixels = 2;
  const MapImage image = RenderMapImage(grid, options);
  ASSERT_EQ(image.pixels.size(), static_cast<std::size_t>(image.width * image.height));
  EXPECT_EQ(image.height, 1 + 2 * 2);
  EXPECT_EQ(image.width, 21 + 2 * 2);
  // Row 2 holds y = 0; column 2 is the sensor's cell, column 22 the hit.
  const auto at = [&](int column, int row) {
    return image.pixels[static_cast<std::size_t>(row * image.width + column)];
  };
  EXPECT_EQ(at(22, 2), MapImage::kOccupied);
  EXPECT_EQ(at(10, 2), MapImage::kFree);
  EXPECT_EQ(at(10, 0), MapImage::kUnknown);
  EXPECT_NEAR(image.origin_m.x(), -0.10, 1e-12);
  EXPECT_NEAR(image.origin_m.y(), -0.10, 1e-12);
}

TEST(MapImage, EmptyGridIsOneUnknownPixel) {
  const MapImage image = RenderMapImage(OccupancyGrid(OccupancyGridOptions{}), MapImageOptions{});
  EXPECT_EQ(image.width, 1);
  EXPECT_EQ(image.pixels.front(), MapImage::kUnknown);
}

TEST(MapImage, DrawsTrajectoryInRed) {
  MapImage map;
  map.width = 20;
  map.height = 10;
  map.resolution_m = 0.1;
  map.pixels.assign(200, MapImage::kFree);
  const std::vector<Pose2D> trajectory = {Pose2D(0.05, 0.55, 0), Pose2D(1.95, 0.55, 0)};
  const RgbImage rgb = DrawTrajectory(map, trajectory);
  ASSERT_EQ(rgb.rgb.size(), 600u);
  const std::size_t mid = 3 * (4 * 20 + 10);  // row 4 (y = 0.55), column 10
  EXPECT_EQ(rgb.rgb[mid], 220);
  EXPECT_EQ(rgb.rgb[mid + 1], 30);
  EXPECT_EQ(rgb.rgb[3 * (0 * 20 + 10)], MapImage::kFree);  // far from the line: grey kept
}

}  // namespace
}  // namespace wsdf
