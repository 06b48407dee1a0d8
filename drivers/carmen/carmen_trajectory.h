#pragma once

#include <cstddef>
#include <vector>

#include "core/common/stamped_pose2d.h"
#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf::carmen {

/// Trajectories extracted from a CARMEN log, one pose per scan, stamp = ipc_timestamp. Free functions;
/// pure; thread-safe.

/// The logged pose of every scan (for the corrected logs: the reference SLAM trajectory).
std::vector<StampedPose2D> LoggedTrajectory(const CarmenLog& log);

/// The odometry pose of every scan that has one; scans without (before the first ODOM line, or when the
/// log has no odometry) are left out and counted in `*scans_without_odometry` (if not null).
std::vector<StampedPose2D> OdometryTrajectory(const CarmenLog& log, std::size_t* scans_without_odometry);

}  // namespace wsdf::carmen
