#pragma once

#include <cstddef>

#include "drivers/carmen/carmen_log_reader.h"
#include "tools/carmen_drift/odometry_drift.h"

namespace wsdf {

/// A CARMEN log with drifting odometry, and what was left out of it.
struct DriftedCarmenLog {
  /// The scans that survive the dropping and have odometry, in order, with the drifted odometry; their
  /// logged (reference) poses are the input's.
  carmen::CarmenLog log;
  std::size_t dropped = 0;           ///< Scans the drift dropped.
  std::size_t without_odometry = 0;  ///< Surviving scans without odometry, left out.
};

/// Applies DriftOdometry to the odometry of `log`'s scans: what wsdf-carmen-drift writes, before its text.
DriftedCarmenLog DriftCarmenLog(const carmen::CarmenLog& log, const OdometryDriftOptions& options);

}  // namespace wsdf
