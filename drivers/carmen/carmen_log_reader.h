#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "drivers/carmen/carmen_log_error.h"
#include "drivers/carmen/carmen_log_parser.h"

namespace wsdf::carmen {

/// Where a scan's odometry pose comes from.
enum class CarmenOdometryMode {
  kAuto,   ///< ODOM messages if the log has any, else the laser message's own odometry triple.
  kLaser,  ///< The second pose triple of FLASER / ROBOTLASER1 (robot_pose).
  kOdom,   ///< Increments recovered from ODOM lines (see OdomIncrementAccumulator).
  kNone,   ///< No odometry.
};

/// Parses "auto", "laser", "odom" or "none"; std::nullopt otherwise.
std::optional<CarmenOdometryMode> ParseCarmenOdometryMode(std::string_view name);

/// Options of ReadCarmenLog.
struct CarmenReaderOptions {
  /// Line parser options (FLASER maximum range, reading-count limit).
  CarmenParserOptions parser;
  /// Source of CarmenScan::odometry_pose.
  CarmenOdometryMode odometry = CarmenOdometryMode::kAuto;

  /// Empty when valid, else what is wrong.
  std::string Validate() const;
};

/// One laser scan of a log. Poses in metres and radians: `logged_pose` in the log's world frame,
/// `odometry_pose` in the odometry frame. Value type; thread-compatible.
struct CarmenScan {
  LaserScan scan;                       ///< Laser frame; stamp = ipc_timestamp.
  double ipc_timestamp_s = 0.0;         ///< The message's ipc_timestamp, seconds (as in the relations files).
  Pose2D logged_pose;                   ///< First pose triple (in corrected logs: the reference SLAM pose).
  std::optional<Pose2D> odometry_pose;  ///< Raw odometry at the scan (odometry frame); nullopt if unknown.
};

/// A whole log with what was read and skipped. Value type; thread-compatible.
struct CarmenLog {
  enum class OdometrySource { kLaserMessage, kOdomMessages, kNone };

  std::vector<CarmenScan> scans;
  OdometrySource odometry_source = OdometrySource::kNone;
  std::size_t lines = 0;                     ///< Lines read.
  std::size_t skipped_lines = 0;             ///< Blank, comment and other-message lines.
  std::size_t odom_messages = 0;             ///< ODOM lines.
  std::size_t reanchored_odom_messages = 0;  ///< ODOM lines that re-anchor at the scan pose (see
                                             ///< OdomIncrementAccumulator); their step is not odometry.
  std::size_t non_monotonic_stamps = 0;      ///< Scans whose ipc_timestamp is below the previous scan's.
  bool gzip_compressed = false;              ///< The file was gzip-compressed.
};

/// Reads a whole CARMEN log (plain or gzip-compressed). The first malformed line aborts reading with a
/// CarmenLogError (a log is a file the user chose; a half-read trajectory would be silently wrong), as
/// do invalid options. Thread-safe (no shared state).
CarmenLog ReadCarmenLog(const std::filesystem::path& path, const CarmenReaderOptions& options = {});

}  // namespace wsdf::carmen
