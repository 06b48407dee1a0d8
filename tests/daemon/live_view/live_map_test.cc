#include "daemon/live_view/live_map.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace wsdf::daemon {
namespace {

/// A scan of one beam straight ahead at `range_m`.
LaserScan OneBeam(float range_m) {
  LaserScan scan;
  scan.range_max_m = 30.0f;
  scan.ranges_m = {range_m};
  return scan;
}

TEST(LiveMap, AnEmptyMapIsOneCellOfNothing) {
  LiveMap map(0.1, 100);
  EXPECT_FALSE(map.changed());
  const LiveMapPicture picture = map.Render();
  EXPECT_EQ(picture.width, 1);
  EXPECT_EQ(picture.height, 1);
  ASSERT_EQ(picture.cells.size(), 1u);
  EXPECT_EQ(picture.cells[0], 0);
}

TEST(LiveMap, HitsLandInTheirMapCellsRowZeroAtTheBottom) {
  LiveMap map(1.0, 100);
  map.AddScan(Pose2D(0.5, 0.5, 0.0), OneBeam(2.0f));       // hit at (2.5, 0.5): cell (2, 0)
  map.AddScan(Pose2D(0.5, 0.5, M_PI / 2), OneBeam(3.0f));  // hit at (0.5, 3.5): cell (0, 3)
  EXPECT_TRUE(map.changed());
  const LiveMapPicture picture = map.Render();
  EXPECT_FALSE(map.changed());
  EXPECT_EQ(picture.width, 3);
  EXPECT_EQ(picture.height, 4);
  EXPECT_DOUBLE_EQ(picture.origin_x_m, 0.0);
  EXPECT_DOUBLE_EQ(picture.origin_y_m, 0.0);
  const auto cell = [&](int x, int y) {
    return picture.cells[static_cast<std::size_t>(y * picture.width + x)];
  };
  EXPECT_GT(cell(2, 0), 0);
  EXPECT_GT(cell(0, 3), 0);
  EXPECT_EQ(cell(0, 0), 0);
  EXPECT_EQ(map.occupied_cells(), 2u);
}

TEST(LiveMap, RepeatedHitsSaturateAt100) {
  LiveMap map(1.0, 100);
  for (int i = 0; i < 3; ++i) map.AddScan(Pose2D(), OneBeam(2.5f));
  const std::uint8_t after_three = map.Render().cells[0];
  for (int i = 0; i < 20; ++i) map.AddScan(Pose2D(), OneBeam(2.5f));
  const std::uint8_t saturated = map.Render().cells[0];
  EXPECT_LT(after_three, saturated);
  EXPECT_EQ(saturated, 100);
  map.AddScan(Pose2D(), OneBeam(2.5f));
  EXPECT_FALSE(map.changed());  // Nothing new to draw.
}

TEST(LiveMap, IgnoresNonHitsAndHitsOutsideItsExtent) {
  LiveMap map(1.0, 10);  // 5 cells either side of the first pose
  map.AddScan(Pose2D(), OneBeam(std::numeric_limits<float>::quiet_NaN()));
  map.AddScan(Pose2D(), OneBeam(30.0f));  // range_max: no return
  map.AddScan(Pose2D(), OneBeam(-1.0f));
  map.AddScan(Pose2D(), OneBeam(8.0f));  // outside the extent
  EXPECT_EQ(map.occupied_cells(), 0u);
  map.AddScan(Pose2D(), OneBeam(3.0f));
  EXPECT_EQ(map.occupied_cells(), 1u);
  map.Clear();
  EXPECT_EQ(map.occupied_cells(), 0u);
  EXPECT_TRUE(map.changed());
}

}  // namespace
}  // namespace wsdf::daemon
