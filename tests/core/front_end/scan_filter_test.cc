#include "core/front_end/scan_filter.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(ScanFilter, DropsAndCountsEveryKindOfInvalidReading) {
  LaserScan scan;
  scan.angle_min_rad = -1.0;
  scan.angle_increment_rad = 0.5;
  scan.range_max_m = 81.91;
  scan.ranges_m = {2.0f,
                   std::numeric_limits<float>::quiet_NaN(),
                   std::numeric_limits<float>::infinity(),
                   -1.0f,
                   0.05f,
                   81.91f,
                   60.0f,
                   3.0f};
  ScanFilterOptions options;
  options.min_range_m = 0.1;
  options.max_range_m = 40.0;
  const FilteredScan f = FilterScan(scan, options);
  EXPECT_EQ(f.stats.beams, 8u);
  EXPECT_EQ(f.stats.kept, 2u);
  EXPECT_EQ(f.stats.non_finite, 2u);
  EXPECT_EQ(f.stats.negative, 1u);
  EXPECT_EQ(f.stats.too_short, 1u);
  EXPECT_EQ(f.stats.no_return, 1u);
  EXPECT_EQ(f.stats.too_long, 1u);
  ASSERT_EQ(f.points_sensor.size(), 2u);
  EXPECT_NEAR(f.points_sensor[0].x(), 2.0 * std::cos(-1.0), 1e-6);
  EXPECT_NEAR(f.points_sensor[0].y(), 2.0 * std::sin(-1.0), 1e-6);
  EXPECT_NEAR(f.points_sensor[1].x(), 3.0 * std::cos(2.5), 1e-6);
  EXPECT_DOUBLE_EQ(f.ranges_m[1], 3.0);
}

TEST(ScanFilter, EmptyScanIsFine) {
  const FilteredScan f = FilterScan(LaserScan{}, ScanFilterOptions{});
  EXPECT_EQ(f.stats.beams, 0u);
  EXPECT_TRUE(f.points_sensor.empty());
}

TEST(ScanFilterOptions, ValidateRejectsInvertedLimits) {
  ScanFilterOptions o;
  EXPECT_TRUE(o.Validate().empty());
  o.max_range_m = 0.05;
  EXPECT_FALSE(o.Validate().empty());
  o = {};
  o.min_range_m = std::nan("");
  EXPECT_FALSE(o.Validate().empty());
}

}  // namespace
}  // namespace wsdf
