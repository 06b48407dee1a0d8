// The reader on the real logs in tests/data (provenance in tests/data/carmen*/README.md).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf::carmen {
namespace {

const std::filesystem::path kData = WSDF_TEST_DATA_DIR;

TEST(CarmenRealLogsTest, ReadsMitCsailRawLog) {
  const CarmenLog log = ReadCarmenLog(kData / "carmen" / "mit-csail.clf");
  ASSERT_EQ(log.scans.size(), 1988u);
  EXPECT_FALSE(log.gzip_compressed);
  EXPECT_EQ(log.lines, 1991u);
  EXPECT_EQ(log.skipped_lines, 3u);
  EXPECT_EQ(log.odom_messages, 0u);
  EXPECT_EQ(log.non_monotonic_stamps, 0u);
  EXPECT_EQ(log.odometry_source, CarmenLog::OdometrySource::kLaserMessage);
  const CarmenScan& first = log.scans.front();
  EXPECT_EQ(first.scan.ranges_m.size(), 361u);
  EXPECT_FLOAT_EQ(first.scan.ranges_m[0], 1.40f);
  EXPECT_DOUBLE_EQ(first.scan.angle_min_rad, -std::numbers::pi / 2);
  EXPECT_NEAR(first.scan.angle_min_rad + 360 * first.scan.angle_increment_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(first.ipc_timestamp_s, 1134864629.895, 1e-3);
  EXPECT_NEAR(log.scans.back().ipc_timestamp_s, 1134865053.892, 1e-3);
  // In this raw log both pose triples are the odometry.
  ASSERT_TRUE(first.odometry_pose.has_value());
  EXPECT_DOUBLE_EQ(first.odometry_pose->x(), first.logged_pose.x());
  EXPECT_DOUBLE_EQ(first.odometry_pose->yaw(), first.logged_pose.yaw());
}

TEST(CarmenRealLogsTest, ReadsIntelCorrectedGzipLog) {
  const CarmenLog log = ReadCarmenLog(kData / "carmen-corrected" / "intel-corrected.log.gz");
  ASSERT_EQ(log.scans.size(), 910u);
  EXPECT_TRUE(log.gzip_compressed);
  EXPECT_EQ(log.scans.front().scan.ranges_m.size(), 180u);
  EXPECT_NEAR(log.scans.front().scan.angle_increment_rad, std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(log.odom_messages, 14541u);
  EXPECT_EQ(log.reanchored_odom_messages, 910u);  // Every scan re-anchors the odometry.
  EXPECT_EQ(log.non_monotonic_stamps, 4u);
  EXPECT_EQ(log.odometry_source, CarmenLog::OdometrySource::kOdomMessages);
}

TEST(CarmenRealLogsTest, ReadsAcesAndFreiburgCorrectedLogs) {
  const CarmenLog aces = ReadCarmenLog(kData / "carmen-corrected" / "aces-corrected.log.gz");
  EXPECT_EQ(aces.scans.size(), 440u);
  EXPECT_EQ(aces.scans.front().scan.ranges_m.size(), 180u);
  const CarmenLog fr079 = ReadCarmenLog(kData / "carmen-corrected" / "freiburg-079-corrected.log.gz");
  EXPECT_EQ(fr079.scans.size(), 4791u);
  EXPECT_EQ(fr079.scans.front().scan.ranges_m.size(), 360u);
  EXPECT_NEAR(fr079.scans.front().scan.angle_increment_rad, std::numbers::pi / 360, 1e-15);
}

// The recovered raw odometry of intel-corrected must drift away from the reference (logged) trajectory
// -- it is not a copy of it -- while each scan-to-scan step stays close to the reference step.
TEST(CarmenRealLogsTest, IntelRecoveredOdometryDriftsFromReference) {
  const CarmenLog log = ReadCarmenLog(kData / "carmen-corrected" / "intel-corrected.log.gz");
  double max_step_difference_m = 0.0, sum_step_difference_m = 0.0;
  std::size_t steps = 0;
  for (std::size_t i = 1; i < log.scans.size(); ++i) {
    const CarmenScan& a = log.scans[i - 1];
    const CarmenScan& b = log.scans[i];
    ASSERT_TRUE(a.odometry_pose && b.odometry_pose);
    const Pose2D odom_step = a.odometry_pose->inverse() * *b.odometry_pose;
    const Pose2D reference_step = a.logged_pose.inverse() * b.logged_pose;
    const double difference_m = (odom_step.translation() - reference_step.translation()).norm();
    max_step_difference_m = std::max(max_step_difference_m, difference_m);
    sum_step_difference_m += difference_m;
    ++steps;
  }
  const double mean_step_difference_m = sum_step_difference_m / static_cast<double>(steps);
  EXPECT_GT(mean_step_difference_m, 1e-4);  // Not identical to the reference.
  EXPECT_LT(mean_step_difference_m, 0.1);   // But an odometry-sized correction per step.
  // Aligned at the first scan, the odometry ends far from the reference: accumulated drift.
  const Pose2D T_ref_odom = log.scans.front().logged_pose * log.scans.front().odometry_pose->inverse();
  const Pose2D last_odom = T_ref_odom * *log.scans.back().odometry_pose;
  EXPECT_GT((last_odom.translation() - log.scans.back().logged_pose.translation()).norm(), 0.5);
}

}  // namespace
}  // namespace wsdf::carmen
