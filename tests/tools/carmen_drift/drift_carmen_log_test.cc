#include "tools/carmen_drift/drift_carmen_log.h"

#include <optional>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

// 50 scans 0.1 m apart along x; every tenth has no odometry. Logged poses are offset from the odometry so
// that the two can be told apart.
carmen::CarmenLog StraightLog() {
  carmen::CarmenLog log;
  for (int i = 0; i < 50; ++i) {
    carmen::CarmenScan scan;
    scan.ipc_timestamp_s = 0.2 * i;
    scan.scan.ranges_m = {1.0f + 0.01f * static_cast<float>(i)};
    scan.logged_pose = Pose2D(0.1 * i, 5.0, 0.0);
    if (i % 10 != 3) scan.odometry_pose = Pose2D(0.1 * i, 0.0, 0.0);
    log.scans.push_back(scan);
  }
  return log;
}

TEST(DriftCarmenLog, KeepsTheSurvivorsWithTheDriftedOdometryAndTheirReference) {
  const carmen::CarmenLog log = StraightLog();
  OdometryDriftOptions options;
  options.scale_error = 0.03;
  options.heading_bias_deg_per_m = 2.0;
  options.drop_probability = 0.2;
  options.seed = 5;
  const DriftedCarmenLog drifted = DriftCarmenLog(log, options);

  std::vector<std::optional<Pose2D>> odometry;
  for (const carmen::CarmenScan& scan : log.scans) odometry.push_back(scan.odometry_pose);
  std::vector<bool> keep;
  const std::vector<std::optional<Pose2D>> expected = DriftOdometry(odometry, options, &keep);

  std::size_t next = 0, dropped = 0, without = 0;
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    if (!keep[i]) {
      ++dropped;
      continue;
    }
    if (!expected[i].has_value()) {
      ++without;
      continue;
    }
    ASSERT_LT(next, drifted.log.scans.size());
    const carmen::CarmenScan& scan = drifted.log.scans[next++];
    EXPECT_DOUBLE_EQ(scan.ipc_timestamp_s, log.scans[i].ipc_timestamp_s);
    EXPECT_EQ(scan.scan.ranges_m, log.scans[i].scan.ranges_m);
    EXPECT_DOUBLE_EQ(scan.logged_pose.y(), 5.0);  // the reference, untouched
    ASSERT_TRUE(scan.odometry_pose.has_value());
    EXPECT_DOUBLE_EQ(scan.odometry_pose->x(), expected[i]->x());
    EXPECT_DOUBLE_EQ(scan.odometry_pose->yaw(), expected[i]->yaw());
  }
  EXPECT_EQ(next, drifted.log.scans.size());
  EXPECT_EQ(drifted.dropped, dropped);
  EXPECT_EQ(drifted.without_odometry, without);
  EXPECT_GT(dropped, 0u);
  EXPECT_GT(without, 0u);
  EXPECT_EQ(drifted.log.scans.size() + dropped + without, log.scans.size());
  // The drift is there: the last survivor's odometry is no longer on the x axis.
  EXPECT_GT(drifted.log.scans.back().odometry_pose->y(), 0.01);
}

TEST(DriftCarmenLog, AnEmptyLogGivesAnEmptyLog) {
  const DriftedCarmenLog drifted = DriftCarmenLog(carmen::CarmenLog{}, OdometryDriftOptions{});
  EXPECT_TRUE(drifted.log.scans.empty());
  EXPECT_EQ(drifted.dropped, 0u);
  EXPECT_EQ(drifted.without_odometry, 0u);
}

}  // namespace
}  // namespace wsdf
