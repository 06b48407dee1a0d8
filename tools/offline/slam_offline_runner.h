#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/stamped_pose2d.h"
#include "core/map/map_image.h"
#include "core/slam/slam_system.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "tools/offline/offline_runner.h"

namespace wsdf {

/// Wall-clock figures of the back-end, measured here in the tool.
struct SlamRunReport {
  double back_end_wall_s = 0.0;      ///< Time in SlamSystem::DoBackEndWork and Finish.
  double optimization_wall_s = 0.0;  ///< Ceres' own solve times (summed).
  double constraint_search_wall_s =
      0.0;  ///< back_end_wall_s − optimisation: node insertion and loop closure.
  SlamBackEndStats back_end;
  double total_real_time_factor(double data_duration_s, double front_end_wall_s) const {
    const double wall_s = front_end_wall_s + back_end_wall_s;
    return wall_s > 0.0 ? data_duration_s / wall_s : 0.0;
  }
};

/// Runs the whole SLAM system over a CARMEN log, synchronously (the back-end's work after every scan, on the
/// same thread: deterministic), and writes the trajectory at the optimised poses. Not thread-safe.
class SlamOfflineRunner {
 public:
  SlamOfflineRunner(const SlamSystemOptions& options, std::size_t max_scans);

  /// Runs the log; when `state` is given, it receives the map (SlamSystem::ExportState()) at the end.
  void Run(const carmen::CarmenLog& log,
           const std::function<void(std::size_t, std::size_t, const FrontEndResult&)>& on_scan,
           SlamState* state = nullptr);

  /// Every scan at its optimised pose: the pose of the last node at or before it, moved by the scan's
  /// front-end motion since that node.
  const std::vector<StampedPose2D>& trajectory() const { return trajectory_; }
  const OfflineRunReport& report() const { return report_; }
  const SlamRunReport& slam_report() const { return slam_report_; }
  /// The occupancy picture from the inserted scans (the nodes) at their optimised poses.
  MapImage RenderMap(const carmen::CarmenLog& log) const;
  /// The back-end counters for the summary JSON.
  nlohmann::json SummaryJson() const;

 private:
  SlamSystemOptions options_;
  std::size_t max_scans_;
  std::vector<StampedPose2D> trajectory_;
  std::vector<std::size_t> node_log_index_;  // log scan index of each node
  std::vector<Pose2D> node_poses_;           // optimised, after Run
  OfflineRunReport report_;
  SlamRunReport slam_report_;
};

}  // namespace wsdf
