#pragma once

#include <functional>

#include "core/common/laser_scan.h"
#include "daemon/server/pose_message.h"

namespace wsdf::runtime {

/// What the pipeline shows of each processed scan to an observer such as the live view: the published pose
/// and the scan it came from, in the base frame. Valid only during the call.
struct ScanObservation {
  const daemon::PoseMessage& pose;
  const LaserScan& scan_base;
  bool inserted = false;  ///< The front-end inserted the scan into its map.
};

/// Called on the front-end thread after every published pose; must return at once (copy and post).
using ScanObserver = std::function<void(const ScanObservation&)>;

}  // namespace wsdf::runtime
