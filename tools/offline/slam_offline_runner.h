#pragma once

#include <cstddef>
#include <functional>
#include <memory>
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
  double back_end_wall_s = 0.0;      ///< Time in the back-end's ProcessQueue and Finish.
  double optimization_wall_s = 0.0;  ///< Ceres' own solve times (summed).
  double constraint_search_wall_s =
      0.0;  ///< back_end_wall_s − optimisation: node insertion and loop closure.
  /// The whole run, from the first scan to the end of the final optimisation: with threads the front-end
  /// and the back-end overlap, so this is less than their sum.
  double run_wall_s = 0.0;
  int threads = 1;
  SlamBackEndStats back_end;
  double total_real_time_factor(double data_duration_s) const {
    return run_wall_s > 0.0 ? data_duration_s / run_wall_s : 0.0;
  }
};

/// Runs the whole SLAM system over a CARMEN log and writes the trajectory at the optimised poses. With one
/// thread the back-end's work follows every scan on the calling thread; with more, the front-end runs on the
/// calling thread and the back-end on its own (fed every inserted scan in order, as the daemon's worker is),
/// its batches of loop-closure searches spread over `threads` workers. The back-end's result does not depend
/// on when its work runs (SlamBackEnd), so every thread count gives the same bytes. Not thread-safe.
class SlamOfflineRunner {
 public:
  /// `threads` ≥ 1 (1: everything on the calling thread).
  SlamOfflineRunner(const SlamSystemOptions& options, std::size_t max_scans, int threads = 1);

  /// Loop closures by appearance (SlamBackEnd::SetLoopClosureProposer) in the next Run; none by default. A
  /// proposer keeps the submaps of the run it served: give each Run a fresh one.
  void SetLoopClosureProposer(std::shared_ptr<LoopClosureProposer> proposer) {
    proposer_ = std::move(proposer);
  }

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
  int threads_;
  std::shared_ptr<LoopClosureProposer> proposer_;
  std::vector<StampedPose2D> trajectory_;
  std::vector<std::size_t> node_log_index_;  // log scan index of each node
  std::vector<Pose2D> node_poses_;           // optimised, after Run
  OfflineRunReport report_;
  SlamRunReport slam_report_;
};

}  // namespace wsdf
