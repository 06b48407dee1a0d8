#include "core/matching/gauss_newton_scan_matcher.h"

#include <gtest/gtest.h>

#include "core/front_end/scan_filter.h"
#include "core/matching/hector_gn_matcher.h"
#include "core/matching/scan_normal_equations.h"
#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

TEST(HectorGnMatcher, ConvergesFromOffset) {
  const auto world = testing::SyntheticWorld::Room();
  HectorGnMatcherOptions options;
  HectorGnMatcher matcher(options);
  const Pose2D first(0, 0, 0), second(0.3, 0.2, 0.05);
  const FilteredScan a = FilterScan(world.Scan(first), ScanFilterOptions{});
  matcher.Insert(a.points_sensor, a.ranges_m, first);
  const FilteredScan b = FilterScan(world.Scan(second), ScanFilterOptions{});
  for (const Pose2D& guess : {Pose2D(0.4, 0.2, 0.05), Pose2D(0.3, 0.1, 0.05), Pose2D(0.3, 0.2, 0.1)}) {
    const ScanMatchResult r = matcher.Match(b.points_sensor, guess);
    ASSERT_TRUE(r.usable()) << ToString(r.termination);
    EXPECT_NEAR(r.T_map_sensor.x(), second.x(), 0.03);
    EXPECT_NEAR(r.T_map_sensor.y(), second.y(), 0.03);
    EXPECT_NEAR(r.T_map_sensor.yaw(), second.yaw(), 0.01);
    const RobustLoss squared;
    EXPECT_LT(ScanCost(matcher.level(0), b.points_sensor, r.T_map_sensor, squared),
              ScanCost(matcher.level(0), b.points_sensor, guess, squared));
    EXPECT_GT(r.iterations, 0);
  }
}

TEST(GaussNewtonScanMatcher, UnknownMapIsSingular) {
  OccupancyGrid grid(OccupancyGridOptions{});
  GaussNewtonScanMatcher matcher{GaussNewtonOptions{}};
  const std::vector<Eigen::Vector2d> points(50, Eigen::Vector2d(1, 0));
  const ScanMatchResult r = matcher.Match(grid, points, Pose2D(), 5);
  EXPECT_EQ(r.termination, MatchTermination::kSingular);
}

}  // namespace
}  // namespace wsdf
