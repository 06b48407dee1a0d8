#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/common/stamped_pose2d.h"
#include "core/front_end/front_end.h"
#include "core/map/map_image.h"
#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf {

/// Timing and memory of one offline run (wall-clock figures are measured here, in the tool, never in the
/// core).
struct OfflineRunReport {
  std::size_t scans = 0;
  double data_duration_s = 0.0;   ///< Last scan stamp − first scan stamp.
  double front_end_wall_s = 0.0;  ///< Wall time spent in FrontEnd::AddScan.
  double latency_p50_ms = 0.0;
  double latency_p99_ms = 0.0;
  double latency_max_ms = 0.0;
  std::size_t map_bytes = 0;  ///< Bytes of the front-end's map pyramid at the end.
  FrontEndStats front_end;
  double real_time_factor() const {
    return front_end_wall_s > 0.0 ? data_duration_s / front_end_wall_s : 0.0;
  }
};

/// Runs the front-end over every scan of a CARMEN log, as fast as possible, and keeps what the outputs need.
/// Not thread-safe.
class OfflineRunner {
 public:
  OfflineRunner(const FrontEndOptions& options, std::size_t max_scans);

  /// Processes the log; `on_scan(done, total, result)` is called after every scan.
  void Run(const carmen::CarmenLog& log,
           const std::function<void(std::size_t, std::size_t, const FrontEndResult&)>& on_scan);

  const std::vector<StampedPose2D>& trajectory() const { return trajectory_; }
  const OfflineRunReport& report() const { return report_; }
  /// The occupancy picture of the map, from the inserted scans at their estimated poses.
  MapImage RenderMap(const carmen::CarmenLog& log) const;

 private:
  FrontEndOptions options_;
  std::size_t max_scans_;
  std::vector<StampedPose2D> trajectory_;
  std::vector<std::size_t> inserted_;  // indices into the log's scans and trajectory_
  OfflineRunReport report_;
};

}  // namespace wsdf
