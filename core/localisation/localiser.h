#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/localisation/relocalisation_candidate_source.h"
#include "core/matching/branch_and_bound_scan_matcher.h"
#include "core/matching/probability_grid.h"
#include "core/slam/slam_state.h"

namespace wsdf {

enum class LocalisationStatus {
  kUninitialised,  ///< No pose yet: searching the map (no set_pose given) or no scan yet.
  kTracking,       ///< The last scans matched the map.
  kLost,           ///< `lost_after_scans` scans in a row did not match: relocalising.
};
std::string_view ToString(LocalisationStatus status);

struct LocaliserOptions {
  /// Tracking: each scan is matched (with the front-end's own matcher, LM or GN) against this many frozen
  /// submaps, those with a node nearest the predicted pose; the best score wins.
  int submaps_per_scan = 2;
  /// A match is good when its score (ScanGridScore, mean probability of the points' cells) reaches this.
  double min_score = 0.5;
  /// ... and it moves the pose no farther than this from the prediction.
  double max_correction_m = 1.0;
  double max_correction_rad = 0.6;
  /// This many bad scans in a row: lost.
  int lost_after_scans = 3;
  /// Relocalisation: branch-and-bound over each candidate submap (see RelocalisationCandidateSource), at
  /// most this many candidates per scan; the window of the options is used when a candidate has a pose
  /// guess, the whole submap otherwise. A found pose is refined with the submap's matcher and kept when its
  /// score reaches `min_score`.
  BranchAndBoundOptions relocalisation = DefaultRelocalisationOptions();
  std::size_t relocalisation_candidates_per_scan = 3;
  /// A relocalised pose is trusted (kTracking) only once this many following scans have matched from it;
  /// one that fails before is dropped as a false relocalisation (0: trust it at once).
  int confirm_scans = 3;
  /// The default candidate source's radius around the last good pose.
  double relocalisation_search_distance_m = 25.0;
  /// Predict with odometry increments when they are given (else: the last pose).
  bool use_odometry = true;

  static BranchAndBoundOptions DefaultRelocalisationOptions();
  std::string Validate() const;
};

/// What the localiser made of one scan.
struct LocalisationResult {
  SensorTime stamp{};
  LocalisationStatus status = LocalisationStatus::kUninitialised;
  Pose2D T_global_base;      ///< Meaningless while kUninitialised.
  double score = 0.0;        ///< Of the best match (0 when none was usable).
  int submap_id = -1;        ///< The submap the scan matched best (-1: none).
  bool relocalised = false;  ///< A relocalisation search proposed this scan's pose (to be confirmed).
};

struct LocaliserStats {
  std::size_t scans = 0;
  std::size_t tracked = 0;                  ///< Scans that matched the map.
  std::size_t lost_episodes = 0;            ///< Transitions into kLost.
  std::size_t relocalisation_searches = 0;  ///< Branch-and-bound searches run.
  std::size_t relocalisations = 0;          ///< ... whose pose was confirmed by the following scans.
  std::size_t relocalisations_dropped = 0;  ///< ... that stopped matching before they were confirmed.
};

/// Localisation-only mode: tracks the robot against the frozen submaps of a loaded map (SlamState) without
/// ever writing them. Each scan is predicted from odometry (or the last pose), matched against the nearest
/// frozen submaps with their own scan matcher, and scored on their probability grids. A robot that stops
/// matching for a few scans is lost and relocalises itself by branch-and-bound over the candidates of a
/// RelocalisationCandidateSource (by default the submaps near its last good pose); with no initial pose
/// (set_pose) it searches the whole map the same way. Memory stays constant: nothing is kept per scan (each
/// submap's probability grid is built once). Pure computation; not thread-safe.
class Localiser {
 public:
  /// `map` must come from SlamSystem::ExportState() or a loaded state file. Uses a
  /// NearbySubmapsCandidateSource unless `candidates` is given.
  Localiser(SlamState map, const LocaliserOptions& options,
            std::unique_ptr<RelocalisationCandidateSource> candidates = nullptr);

  /// The robot is at `T_global_base` now (an operator's or a launch file's initial pose): tracking starts
  /// from there with the next scan.
  void set_pose(const Pose2D& T_global_base);
  /// Forgets the pose (an operator's "relocalise"): the next scans search the whole map as at start. The
  /// map, its grids and the candidate source (a bag-of-words database) are kept, so this costs nothing.
  void Forget();

  /// Localises one scan; `T_odom_base` is the odometry pose at the scan's stamp, if any.
  LocalisationResult AddScan(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base);

  LocalisationStatus status() const { return status_; }
  const SlamState& map() const { return map_; }
  const LocaliserStats& stats() const { return stats_; }
  /// Bytes of what the localiser built on top of the map (the probability grids).
  std::size_t MemoryBytes() const;

 private:
  struct Match {
    bool good = false;
    Pose2D T_global_base;
    double score = 0.0;
    int submap_id = -1;
  };

  Pose2D Predict(const std::optional<Pose2D>& T_odom_base) const;
  /// Matches against the frozen submaps nearest `predicted` (the best of them).
  Match Track(std::span<const Eigen::Vector2d> points_sensor, const Pose2D& predicted) const;
  /// Refines `initial` in one submap with its matcher and scores it.
  Match MatchInSubmap(std::size_t index, std::span<const Eigen::Vector2d> points_sensor,
                      const Pose2D& initial_T_global_base) const;
  Match Relocalise(std::span<const Eigen::Vector2d> points_sensor);
  void Accept(const Match& match);

  SlamState map_;
  LocaliserOptions options_;
  std::unique_ptr<RelocalisationCandidateSource> candidates_;
  std::vector<ProbabilityGrid> grids_;  // by submap index
  /// Where each submap was built from: the global positions of the nodes inserted into it (its grid's centre
  /// when the state has none), by submap index. Tracking matches against the submaps built nearest the robot.
  std::vector<std::vector<Eigen::Vector2d>> built_from_;
  LocalisationStatus status_ = LocalisationStatus::kUninitialised;
  bool has_pose_ = false;  // a plain flag and pose, not std::optional<Pose2D> (GCC 12 -O3 false positives)
  Pose2D T_global_base_;
  bool has_good_pose_ = false;
  Pose2D last_good_T_global_base_;
  bool has_odometry_ = false;
  Pose2D last_T_odom_base_;
  int bad_scans_ = 0;
  int confirming_ = 0;  // scans still to match before a relocalised pose is trusted
  LocaliserStats stats_;
};

}  // namespace wsdf
