#include "drivers/carmen/carmen_trajectory.h"

#include <gtest/gtest.h>

namespace wsdf::carmen {
namespace {

CarmenLog TwoScanLog() {
  CarmenLog log;
  CarmenScan first;
  first.ipc_timestamp_s = 1.5;
  first.logged_pose = Pose2D(1, 2, 0.5);
  CarmenScan second;
  second.ipc_timestamp_s = 2.5;
  second.logged_pose = Pose2D(3, 4, -0.5);
  second.odometry_pose = Pose2D(5, 6, 0.25);
  log.scans = {first, second};
  return log;
}

TEST(CarmenTrajectoryTest, LoggedTrajectoryHasOnePosePerScan) {
  const std::vector<StampedPose2D> trajectory = LoggedTrajectory(TwoScanLog());
  ASSERT_EQ(trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(trajectory[0].stamp_s, 1.5);
  EXPECT_DOUBLE_EQ(trajectory[0].pose.x(), 1.0);
  EXPECT_DOUBLE_EQ(trajectory[1].pose.yaw(), -0.5);
}

TEST(CarmenTrajectoryTest, OdometryTrajectorySkipsAndCountsScansWithoutOdometry) {
  std::size_t without = 99;
  const std::vector<StampedPose2D> trajectory = OdometryTrajectory(TwoScanLog(), &without);
  ASSERT_EQ(trajectory.size(), 1u);
  EXPECT_EQ(without, 1u);
  EXPECT_DOUBLE_EQ(trajectory[0].stamp_s, 2.5);
  EXPECT_DOUBLE_EQ(trajectory[0].pose.x(), 5.0);
}

}  // namespace
}  // namespace wsdf::carmen
