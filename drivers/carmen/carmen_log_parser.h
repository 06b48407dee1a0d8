#pragma once

#include <string>
#include <string_view>

#include "drivers/carmen/carmen_records.h"

namespace wsdf::carmen {

/// Options of ParseCarmenLine.
struct CarmenParserOptions {
  /// "No return" range given to FLASER scans, metres (FLASER lines carry no maximum range; the SICK
  /// logs write 81.91 m for no return, so anything at or above this value is no hit).
  double flaser_max_range_m = 81.9;
  /// Largest beam (and remission) count accepted in one message; larger counts are malformed input.
  long long max_readings = 10000;

  /// Empty when valid, else what is wrong.
  std::string Validate() const;
};

/// Parses one line of a CARMEN log (without or with its line terminator).
///
/// Records: `FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname
/// logger_timestamp`, `ROBOTLASER1 laser_type start_angle fov angular_resolution maximum_range accuracy
/// remission_mode n r1..rn m e1..em laser_pose(3) robot_pose(3) tv rv forward_safety_dist
/// side_safety_dist turn_axis ipc_timestamp ipc_hostname logger_timestamp`, and `ODOM x y theta tv rv
/// accel ipc_timestamp ipc_hostname logger_timestamp`. Blank lines, `#` comments and any other message
/// type are returned as CarmenSkippedLine.
///
/// FLASER beam geometry follows CARMEN's own log reader (readlog.c, carmen_laser_guess_*): the first beam
/// is at -90 deg; the step is 1 deg for 180/181 beams, 0.5 deg for 360/361, 0.25 deg for 400/401 and
/// 180 deg / (n - 1) otherwise. So a 180-beam scan covers -90..+89 deg (the SICK's last beam dropped).
///
/// A malformed line (wrong token count, a non-numeric token, a beam count that is not a positive integer
/// or exceeds `max_readings`, non-finite poses, timestamps or laser geometry) gives a CarmenParseError;
/// NaN, inf or negative *ranges* are kept (ScanFilter drops and counts them). Never throws on input.
/// Pure function; thread-safe.
CarmenLine ParseCarmenLine(std::string_view line, const CarmenParserOptions& options = {});

}  // namespace wsdf::carmen
