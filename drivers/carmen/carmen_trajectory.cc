#include "drivers/carmen/carmen_trajectory.h"

namespace wsdf::carmen {

std::vector<StampedPose2D> LoggedTrajectory(const CarmenLog& log) {
  std::vector<StampedPose2D> trajectory;
  trajectory.reserve(log.scans.size());
  for (const CarmenScan& scan : log.scans) trajectory.push_back({scan.ipc_timestamp_s, scan.logged_pose});
  return trajectory;
}

std::vector<StampedPose2D> OdometryTrajectory(const CarmenLog& log, std::size_t* scans_without_odometry) {
  std::vector<StampedPose2D> trajectory;
  trajectory.reserve(log.scans.size());
  std::size_t missing = 0;
  for (const CarmenScan& scan : log.scans) {
    if (scan.odometry_pose) {
      trajectory.push_back({scan.ipc_timestamp_s, *scan.odometry_pose});
    } else {
      ++missing;
    }
  }
  if (scans_without_odometry != nullptr) *scans_without_odometry = missing;
  return trajectory;
}

}  // namespace wsdf::carmen
