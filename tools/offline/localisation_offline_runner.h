#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/stamped_pose2d.h"
#include "core/localisation/localiser.h"
#include "core/slam/slam_state.h"
#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf {

/// What LocalisationOfflineRunner::Run should do beyond localising every scan once.
struct LocalisationRunRequest {
  std::size_t max_scans = static_cast<std::size_t>(-1);
  /// Start tracking from this pose (else: search the whole map).
  std::optional<Pose2D> initial_T_global_base;
  /// Kidnapped robot: scans with stamps in [kidnap_at_s, kidnap_at_s + kidnap_duration_s) (seconds after the
  /// first scan) are left out and the odometry after the gap continues from where it stopped, as if the robot
  /// had been carried away with its wheels still. 0 duration: no kidnapping.
  double kidnap_at_s = 0.0;
  double kidnap_duration_s = 0.0;
  /// Replay the log this many times with one Localiser (memory must not grow); the trajectory is the
  /// last pass's.
  int repeat = 1;
};

/// Per pass: wall time and peak RSS after it (measured here, in the tool).
struct LocalisationPassReport {
  double wall_s = 0.0;
  double peak_rss_mib = 0.0;
  std::size_t tracked = 0;  ///< Scans of this pass that ended tracking.
};

/// Runs the localisation-only mode (Localiser) over a CARMEN log against a loaded map, synchronously, as fast
/// as possible. Not thread-safe.
class LocalisationOfflineRunner {
 public:
  /// `candidates`: the localiser's relocalisation source (nullptr: its default, the submaps near its last
  /// pose).
  LocalisationOfflineRunner(const SlamState& map, const LocaliserOptions& options,
                            std::unique_ptr<RelocalisationCandidateSource> candidates = nullptr);

  void Run(const carmen::CarmenLog& log, const LocalisationRunRequest& request);

  /// Every scan of the last pass that had a pose (kTracking or kLost) at it.
  const std::vector<StampedPose2D>& trajectory() const { return trajectory_; }
  const std::vector<LocalisationPassReport>& passes() const { return passes_; }
  const LocaliserStats& stats() const { return localiser_.stats(); }
  /// Kidnapping (last pass): scans after the gap until the localiser was tracking again after having been
  /// lost; -1 if it never was lost after the gap, or never recovered.
  int scans_to_recover() const { return scans_to_recover_; }
  int scans_to_lost() const { return scans_to_lost_; }
  double data_duration_s() const { return data_duration_s_; }
  nlohmann::json SummaryJson() const;

 private:
  Localiser localiser_;
  std::vector<StampedPose2D> trajectory_;
  std::vector<LocalisationPassReport> passes_;
  int scans_to_recover_ = -1;
  int scans_to_lost_ = -1;
  double data_duration_s_ = 0.0;
};

}  // namespace wsdf
