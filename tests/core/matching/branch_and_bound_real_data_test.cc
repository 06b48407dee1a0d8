// Branch and bound on real scans: a submap of the Intel lab (reference poses of intel-corrected), and scans
// of the same area matched from a guess metres and degrees off, as a loop closure would be.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/front_end/scan_filter.h"
#include "core/matching/branch_and_bound_scan_matcher.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "tests/core/matching/real_submap.h"

namespace wsdf {
namespace {

TEST(BranchAndBoundRealData, IntelScansAreFoundFromAFarGuess) {
  const carmen::CarmenLog log =
      carmen::ReadCarmenLog(WSDF_TEST_DATA_DIR "/carmen-corrected/intel-corrected.log.gz");
  ASSERT_GT(log.scans.size(), 100u);
  const ProbabilityGrid grid = testing::RealSubmapGrid(log, 0, 60);
  BranchAndBoundOptions options;
  options.window_x_m = 3.5;
  options.window_y_m = 3.5;
  options.window_yaw_rad = 0.2618;  // 15°
  const BranchAndBoundScanMatcher matcher(grid, options);
  int found = 0;
  for (std::size_t i = 5; i < 60; i += 6) {
    const carmen::CarmenScan& scan = log.scans[i];
    const std::vector<Eigen::Vector2d> points = FilterScan(scan.scan, ScanFilterOptions{}).points_sensor;
    const Pose2D& truth = scan.logged_pose;
    const Pose2D guess(truth.x() + 1.7, truth.y() - 1.2, truth.yaw() + 0.15);
    const BranchAndBoundResult result = matcher.Match(guess, points);
    ASSERT_TRUE(result.found) << "scan " << i;
    EXPECT_LT((result.T_map_sensor.translation() - truth.translation()).norm(), 0.1) << "scan " << i;
    EXPECT_LT(std::abs(NormalizeAngle(result.T_map_sensor.yaw() - truth.yaw())), 0.03) << "scan " << i;
    EXPECT_LT(result.diagnostics.nodes_visited, result.diagnostics.candidates / 100) << "scan " << i;
    ++found;
  }
  EXPECT_EQ(found, 10);
}

}  // namespace
}  // namespace wsdf
