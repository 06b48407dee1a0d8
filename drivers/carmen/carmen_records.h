#pragma once

#include <string>
#include <variant>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"

namespace wsdf::carmen {

/// One laser message of a CARMEN log (`FLASER` or `ROBOTLASER1`). Poses are in the log's world frame
/// (metres, radians); `scan` is in the laser frame (x forward, y left) with stamp = ipc_timestamp.
/// Value type; thread-compatible.
struct CarmenLaserRecord {
  enum class Type { kFlaser, kRobotLaser1 };
  Type type = Type::kFlaser;
  LaserScan scan;                   ///< Ranges as logged (NaN, inf, negative values kept).
  double ipc_timestamp_s = 0.0;     ///< Message time (the time the Freiburg relations refer to), seconds.
  double logger_timestamp_s = 0.0;  ///< Time the logger wrote the line, seconds.
  Pose2D laser_pose;                ///< First pose triple: FLASER `x y theta`, ROBOTLASER1 `laser_pose_*`.
  Pose2D robot_pose;  ///< Second triple: FLASER `odom_x odom_y odom_theta`, ROBOTLASER1 `robot_pose_*`.
};

/// One `ODOM` message: the base's odometry pose and velocities.
struct CarmenOdomRecord {
  Pose2D pose;                      ///< Odometry pose in the odometry frame.
  double tv_m_per_s = 0.0;          ///< Translational velocity, m/s.
  double rv_rad_per_s = 0.0;        ///< Rotational velocity, rad/s.
  double accel_m_per_s2 = 0.0;      ///< Acceleration, m/s².
  double ipc_timestamp_s = 0.0;     ///< Message time, seconds.
  double logger_timestamp_s = 0.0;  ///< Logger time, seconds.
};

/// A line without a record we use: blank, `#` comment, or another message type (PARAM, NEFF, SYNC, ...).
struct CarmenSkippedLine {
  enum class Reason { kBlank, kComment, kOtherMessage };
  Reason reason = Reason::kBlank;
};

/// A malformed line. `message` says what is wrong, e.g. `FLASER: expected 372 tokens, got 371`.
struct CarmenParseError {
  std::string message;
};

/// The outcome of parsing one line.
using CarmenLine = std::variant<CarmenSkippedLine, CarmenLaserRecord, CarmenOdomRecord, CarmenParseError>;

}  // namespace wsdf::carmen
