#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/back_end/loop_closure_loss.h"
#include "core/common/parallel_for.h"
#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/matching/adaptive_voxel_filter.h"
#include "core/matching/branch_and_bound_scan_matcher.h"
#include "core/slam/loop_closure_proposer.h"
#include "core/submaps/submap.h"

namespace wsdf {

struct SlamState;   // core/slam/slam_state.h
class PoseGraph2D;  // core/back_end/pose_graph_2d.h; forward-declared so that users of the back-end do not
                    // compile the pose graph's header.

/// Loop closure's branch-and-bound options: the matcher's defaults, with scan points beyond 15 m left out of
/// the search (they set the angular step δθ: 15 m instead of 30 m halves the rotations searched; on CSAIL,
/// intel, aces and the drifting variants the accuracy stayed within 1 mm, docs/BENCHMARKS.md §9.1).
inline BranchAndBoundOptions DefaultLoopClosureMatching() {
  BranchAndBoundOptions options;
  options.max_range_m = 15.0;
  return options;
}

struct SlamBackEndOptions {
  /// Pose graph: the robust loss on loop closures and its scale (standard deviations), and the budget of each
  /// optimisation (whichever comes first; offline runs stay deterministic while the iteration limit binds).
  LoopClosureLoss loop_closure_loss = LoopClosureLoss::kHuber;
  double loop_closure_loss_scale = 5.0;
  int max_optimizer_iterations = 20;
  double max_optimizer_time_s = 5.0;
  /// Branch-and-bound window and minimum score for loop closure.
  BranchAndBoundOptions loop_closure = DefaultLoopClosureMatching();
  /// The scan points branch-and-bound scores (the refinement uses the whole scan): Cartographer's
  /// loop-closure voxel filter (0.9 m, at least 100 points).
  AdaptiveVoxelFilterOptions loop_closure_voxel_filter;
  /// Candidates: finished submaps with a node (a scan inserted into them) within this distance of the scan's
  /// global estimate. Not the submap's origin: with scans ~1 m apart a submap spans ~100 m of corridor, and a
  /// scan in its middle is far from its origin (docs/BENCHMARKS.md §9.2).
  double loop_closure_search_distance_m = 15.0;
  /// Budget per node: search loop closures for every n-th node only, against at most this many candidates
  /// (the nearest first). What is skipped is counted (SlamBackEndStats::candidates_skipped).
  int loop_closure_every_n_nodes = 3;
  int max_candidates_per_node = 3;
  /// Submaps whose last scan is fewer than this many nodes before the scan are not loop-closure candidates:
  /// they are already tied to it through the front-end's overlapping submaps, and would eat the budget.
  int min_loop_node_separation = 120;
  /// A candidate submap that the last optimisation already ties to the recent path (it kept a loop closure
  /// to it from a node at most this far back along the front-end's path) is searched in the small window
  /// below instead of the full one: the graph knows where the scan lies in it to about the front-end's drift
  /// over that path. The full window is for the first closure to a submap, when the drift is unknown. On
  /// CSAIL 331 of 1061 searches are tracked: constraint search −21 %, closures the gate leaves out 12 → 2
  /// (so fewer second solves), the same accuracy; the 33 drifting logs give the same count below 0.5 m
  /// (docs/BENCHMARKS.md §9.7). 0: always the full window.
  double tracked_loop_closure_path_m = 10.0;
  double tracked_window_m = 1.0;
  double tracked_window_yaw_rad = 0.17453292519943295;  // 10°
  /// Each optimisation solves with every loop closure, then leaves out those still more than this many
  /// standard deviations off (the rest of the graph contradicts them: false closures) and solves again; the
  /// next optimisation judges them afresh. 0: one pass with every closure. The strong closures above pull
  /// hard (a false 2 m / 30° closure bent the synthetic loop by 0.23 m under Huber 5σ alone); this keeps one
  /// false closure from bending the map.
  double loop_closure_max_residual_sigmas = 100.0;
  /// A refined loop closure that moves farther than this from the branch-and-bound pose is rejected.
  double max_refinement_correction_m = 0.3;
  /// The refinement matches on this many of the submap's finest pyramid levels, from the branch-and-bound
  /// pose (already within a cell of the optimum). The whole pyramid (3 levels; the coarsest 4× the cell)
  /// let refinements slide 0.1-0.25 m along corridors; 2 levels: CSAIL all 0.0306 → 0.0297 m, long
  /// 0.0465 → 0.0460 m, relocalisation 79.6 → 82.3 % on the map it makes, the 33 drifting logs unchanged
  /// but aces@B 0.375 → 0.334 m (docs/BENCHMARKS.md §9.8).
  int loop_closure_refinement_levels = 2;
  /// Optimise after every n new nodes (and at Finish()).
  int optimize_every_n_nodes = 30;
  /// Drop each node's scan points once its loop-closure search is done (they are not read again), so that
  /// a long-running back-end (the daemon) does not keep every scan; finished submaps hold the map.
  bool release_node_points = false;
  /// Standard deviations of the constraints. Scan-to-submap from the front-end's own match, and loop
  /// closures (under the Huber loss above). A verified loop closure is trusted more than one front-end
  /// match, as in Cartographer's defaults (loop closure weights 1.1e4 / 1e5 against 5e2 / 1.6e3 for the
  /// matches): with the closures weaker (0.05 m / 0.01 rad, Huber 1σ, against 0.02 m / 0.004 rad) the
  /// chains of intra-submap constraints held a drifted loop open (docs/BENCHMARKS.md §9.2).
  double intra_submap_sigma_m = 0.03;
  double intra_submap_sigma_rad = 0.007;
  /// The scan-to-submap constraint's translation takes the shape of the front-end's match covariance
  /// (SlamNode::match_translation_covariance): σ = intra_submap_sigma_m along the best-constrained
  /// direction and σ·√(λ_max/λ_min), at most this many times σ, along the direction the match sees least
  /// (a corridor's axis), so that odometry and loop closures can move the graph where the geometry cannot.
  /// Only for scans with odometry. 1: isotropic. 3: over the 60 drifting logs ATE summed 9.79 → 9.04 m,
  /// aces@Q 1.27 → 0.66 m, no log worse by more than 8 mm; CSAIL long relations 0.0456 → 0.0445 m
  /// (docs/BENCHMARKS.md §9.14).
  double intra_submap_max_anisotropy = 3.0;
  double loop_closure_sigma_m = 0.01;
  double loop_closure_sigma_rad = 0.003;
  /// Odometry between consecutive nodes: a floor plus a part per metre travelled, so that a log whose
  /// odometry drifts is not trusted blindly (heading biases of ~2°/m are tolerated).
  double odometry_sigma_m = 0.05;
  double odometry_sigma_per_m = 0.1;
  double odometry_sigma_rad = 0.02;
  double odometry_sigma_rad_per_m = 0.1;

  std::string Validate() const;
};

/// What the front-end hands the back-end for one inserted scan: a node of the pose graph.
struct SlamNode {
  SensorTime stamp{};                 ///< The scan's stamp.
  Pose2D T_local_base;                ///< The front-end's estimate in its local frame.
  std::optional<Pose2D> T_odom_base;  ///< Odometry at the scan, if any.
  /// The front-end match's covariance of the translation, in its local frame (x, y), when it matched.
  std::optional<Eigen::Matrix2d> match_translation_covariance;
  Pose2D T_base_sensor;
  std::vector<Eigen::Vector2d> points_sensor;  ///< The filtered scan, for loop-closure matching.
  /// The filtered scan's measured ranges (one per point), as the front-end inserted them: what a copy of
  /// the scan's submaps needs (the daemon's saves while mapping). The back-end does not keep them.
  std::vector<double> ranges_m;
  /// The submaps the scan went into (oldest first) and the one it finished, if any.
  std::vector<std::shared_ptr<const Submap>> submaps;
  std::shared_ptr<const Submap> finished;
};

/// Counters over the whole run (times are measured by the caller and added with AddTimes()).
struct SlamBackEndStats {
  std::size_t nodes = 0;
  std::size_t submaps = 0;
  std::size_t finished_submaps = 0;
  std::size_t loop_closures_tried = 0;     ///< Branch-and-bound searches run.
  std::size_t loop_closures_accepted = 0;  ///< ... that reached the minimum score and refined well.
  std::size_t loop_closures_rejected = 0;
  std::size_t candidates_skipped = 0;  ///< Candidates beyond max_candidates_per_node.
  std::size_t tracked_searches = 0;  ///< Of the tried, run in the small window (tracked_loop_closure_path_m).
  std::size_t searches_skipped = 0;  ///< Nodes due a search while searching was off (a back-end behind).
  std::size_t loop_closures_disabled = 0;  ///< Accepted ones left out of the last optimisation (outliers).
  /// With a LoopClosureProposer: the finished submaps looked up by appearance, the places it proposed, and
  /// those the back-end's own search confirmed (also counted in loop_closures_tried / accepted / rejected).
  std::size_t appearance_queries = 0;
  std::size_t appearance_proposals = 0;
  std::size_t appearance_closures = 0;
  std::size_t optimizations = 0;
  int optimizer_iterations = 0;
  double optimizer_solve_time_s = 0.0;  ///< Sum of Ceres' own solve times.
};

/// The Cartographer-style back-end: a pose graph of scan and submap nodes, constraints from the front-end's
/// scan-to-submap matches, from odometry and from loop closures (branch-and-bound on a finished submap's
/// probability grid, then refinement with the submap's own matcher: LM on its WSDF for wsdf-lm, GN on its
/// occupancy grid for hector-gn), and sparse pose adjustment. Pure computation and deterministic: AddNode()
/// only queues; ProcessQueue() does the slow work and may run on another thread than the front-end if the
/// caller serialises access. The loop-closure searches of the nodes between two optimisations read only
/// the graph as that optimisation left it, so they are independent: they run as one batch (concurrently
/// through SetParallelFor()) just before the next optimisation or at the end of ProcessQueue(), and their
/// results are applied in node and candidate order — the same outcome for any batching or thread count.
/// Not thread-safe.
class SlamBackEnd {
 public:
  explicit SlamBackEnd(const SlamBackEndOptions& options);
  ~SlamBackEnd();
  SlamBackEnd(const SlamBackEnd&) = delete;
  SlamBackEnd& operator=(const SlamBackEnd&) = delete;

  /// Queues a node (cheap).
  void AddNode(SlamNode node);
  /// Adds the queued nodes to the graph, searches their loop closures and optimises when due. Returns
  /// the number of nodes processed.
  std::size_t ProcessQueue();
  /// Processes what is queued and optimises once more.
  void Finish();
  /// Turns the loop-closure search of the nodes processed next off (counted in searches_skipped) or back
  /// on: a real-time caller that falls behind (a backlog, or a shutdown with nodes still queued) keeps the
  /// graph and its optimisation and skips the expensive part. On by default.
  void SetLoopClosureSearch(bool enabled) { search_enabled_ = enabled; }
  /// How the batch of loop-closure searches runs (default: one after the other on the calling thread). The
  /// jobs only read the back-end; the caller's ParallelFor may run them on other threads.
  void SetParallelFor(ParallelFor parallel_for) { parallel_for_ = std::move(parallel_for); }
  /// Loop closures by appearance (none by default): every finished submap is looked up among the submaps
  /// finished at least min_loop_node_separation nodes before, wherever the estimate has drifted to, and a
  /// proposed place is searched like a tracked candidate (the small window around it, the same minimum
  /// score and refinement) from the node that finished the submap. Set before the first node.
  void SetLoopClosureProposer(std::shared_ptr<LoopClosureProposer> proposer) {
    proposer_ = std::move(proposer);
  }

  /// The correction for the front-end: local (front-end) frame to the optimised global frame.
  const Pose2D& T_global_local() const { return T_global_local_; }
  /// Optimised global pose of node i (in AddNode order) and its local pose.
  Pose2D NodePose(std::size_t i) const;
  const Pose2D& NodeLocalPose(std::size_t i) const { return nodes_[i].T_local_base; }
  std::size_t num_nodes() const { return nodes_.size(); }
  /// Global pose of a submap's grid frame (the local frame the submap's cells are stored in).
  Pose2D T_global_grid(const Submap& submap) const;
  const std::vector<std::shared_ptr<const Submap>>& submaps() const { return submaps_; }
  const SlamBackEndStats& stats() const { return stats_; }

  /// Fills the submaps (all of them, at their optimised poses), the pose graph and T_global_local of
  /// `state`; call after Finish() so that no submap is written any more.
  void ExportState(SlamState* state) const;

  /// Lets tests inject a constraint (a false loop closure) as if a search had found it.
  void AddLoopClosureForTesting(std::size_t node, int submap_id, const Pose2D& T_submap_base);

 private:
  struct Node {
    int id;  // ScanNodeId::value
    SensorTime stamp{};
    Pose2D T_local_base;
    // A flag and a plain pose, not std::optional<Pose2D>: GCC 12 -O3 reports a false -Wmaybe-uninitialized on
    // the optional's payload when Node is copied or moved.
    bool has_odometry = false;
    Pose2D T_odom_base;
    Pose2D T_base_sensor;
    double path_m = 0.0;  // the front-end's path length from the first node
    std::vector<Eigen::Vector2d> points_sensor;
    std::vector<Eigen::Vector2d> coarse_points_sensor;  // voxel-filtered, for branch-and-bound
  };
  struct FinishedSubmap {
    std::shared_ptr<const Submap> submap;
    std::unique_ptr<BranchAndBoundScanMatcher> matcher;
    std::size_t last_node;           // the last node inserted into it: closures to it are not loops
    std::vector<std::size_t> nodes;  // the nodes inserted into it (indices into nodes_), for the distance
  };

  struct AppearanceQuery {
    std::size_t node_index;      // the node that finished the submap
    std::size_t finished_index;  // into finished_
  };
  struct LoopClosureSearch {
    std::size_t node_index;
    std::size_t finished_index;           // into finished_
    bool tracked = false;                 // searched in the small window
    std::optional<Pose2D> T_submap_base;  // the result: a loop closure found
  };

  void AddToGraph(SlamNode node);
  int EnsureSubmapNode(const std::shared_ptr<const Submap>& submap);
  /// Adds the searches of `node_index` (the nearest candidates within the budget) to `searches`.
  void FindLoopClosureCandidates(std::size_t node_index, std::vector<LoopClosureSearch>* searches);
  /// Runs the searches of the nodes queued in pending_searches_ (through parallel_for_) and adds the closures
  /// found, in order.
  void RunPendingSearches();
  /// Branch and bound plus refinement for one search; const (it may run on any thread).
  std::optional<Pose2D> MatchLoopClosure(std::size_t node_index, const FinishedSubmap& candidate,
                                         bool tracked) const;
  /// The same from a given pose of the scan's sensor in the submap's grid frame.
  std::optional<Pose2D> MatchLoopClosureFrom(std::size_t node_index, const FinishedSubmap& candidate,
                                             const Pose2D& initial_T_grid_sensor, bool tracked) const;
  /// The appearance queries of pending_appearance_, one after the other in node order.
  void RunAppearanceQueries();
  /// Counts one search (tried, tracked, accepted or rejected) and adds its closure, if found; true if so.
  bool RecordSearch(std::size_t node_index, int submap_id, bool tracked,
                    const std::optional<Pose2D>& T_submap_base);
  /// A loop-closure constraint of node `node` (index into nodes_) to submap `submap_id`, with the closures'
  /// standard deviations.
  void AddLoopClosure(std::size_t node, int submap_id, const Pose2D& T_submap_base);
  void ReleasePoints(std::size_t node_index);
  void Optimize();

  SlamBackEndOptions options_;
  std::unique_ptr<PoseGraph2D> graph_;
  std::vector<SlamNode> queue_;
  std::vector<Node> nodes_;
  std::vector<std::shared_ptr<const Submap>> submaps_;           // by id
  std::vector<int> submap_nodes_;                                // SubmapId::value by submap id
  std::vector<std::size_t> submap_last_node_;                    // by submap id
  std::vector<std::vector<std::size_t>> submap_inserted_nodes_;  // by submap id, until it is finished
  std::vector<FinishedSubmap> finished_;
  /// By submap id: the latest node with a loop closure to it that the last optimisation kept (enabled), if
  /// any.
  std::vector<std::optional<std::size_t>> submap_last_closure_node_;
  Pose2D T_global_local_;
  std::size_t nodes_since_optimization_ = 0;
  bool search_enabled_ = true;
  std::vector<std::size_t> pending_searches_;  // nodes whose search waits for the batch
  std::shared_ptr<LoopClosureProposer> proposer_;
  std::vector<AppearanceQuery> pending_appearance_;
  std::size_t proposer_added_ = 0;  // finished_[0, proposer_added_) are in the proposer's database
  ParallelFor parallel_for_ = RunSerially;
  SlamBackEndStats stats_;
};

}  // namespace wsdf
