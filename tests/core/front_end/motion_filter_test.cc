#include "core/front_end/motion_filter.h"

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(MotionFilter, InsertsFirstScanThenOnDistanceAngleOrTime) {
  MotionFilterOptions options;
  options.min_distance_m = 0.2;
  options.min_angle_rad = 0.1;
  options.max_interval_s = 5.0;
  MotionFilter filter(options);
  EXPECT_TRUE(filter.ShouldInsert(SensorTimeFromSeconds(0.0), Pose2D(0, 0, 0)));
  EXPECT_FALSE(filter.ShouldInsert(SensorTimeFromSeconds(1.0), Pose2D(0.1, 0, 0.05)));
  EXPECT_TRUE(filter.ShouldInsert(SensorTimeFromSeconds(2.0), Pose2D(0.21, 0, 0)));
  EXPECT_FALSE(filter.ShouldInsert(SensorTimeFromSeconds(3.0), Pose2D(0.21, 0, 0.09)));
  EXPECT_TRUE(filter.ShouldInsert(SensorTimeFromSeconds(4.0), Pose2D(0.21, 0, 0.11)));
  EXPECT_FALSE(filter.ShouldInsert(SensorTimeFromSeconds(8.9), Pose2D(0.21, 0, 0.11)));
  EXPECT_TRUE(filter.ShouldInsert(SensorTimeFromSeconds(9.0), Pose2D(0.21, 0, 0.11)));
}

TEST(MotionFilterOptions, RejectsNegativeThresholds) {
  MotionFilterOptions options;
  EXPECT_TRUE(options.Validate().empty());
  options.min_distance_m = -1;
  EXPECT_FALSE(options.Validate().empty());
}

}  // namespace
}  // namespace wsdf
