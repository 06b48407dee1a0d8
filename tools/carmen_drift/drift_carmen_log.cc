#include "tools/carmen_drift/drift_carmen_log.h"

#include <optional>
#include <vector>

namespace wsdf {

DriftedCarmenLog DriftCarmenLog(const carmen::CarmenLog& log, const OdometryDriftOptions& options) {
  std::vector<std::optional<Pose2D>> odometry;
  odometry.reserve(log.scans.size());
  for (const carmen::CarmenScan& scan : log.scans) odometry.push_back(scan.odometry_pose);
  std::vector<bool> keep;
  const std::vector<std::optional<Pose2D>> drifted = DriftOdometry(odometry, options, &keep);
  DriftedCarmenLog result;
  result.log.odometry_source = log.odometry_source;
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    if (!keep[i]) {
      ++result.dropped;
    } else if (!drifted[i].has_value()) {
      ++result.without_odometry;  // a FLASER line needs an odometry triple
    } else {
      result.log.scans.push_back(log.scans[i]);
      result.log.scans.back().odometry_pose = drifted[i];
    }
  }
  return result;
}

}  // namespace wsdf
