#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/common/sensor_time.h"
#include "core/common/stamped_pose2d.h"
#include "core/front_end/front_end.h"
#include "core/map/map_image.h"
#include "core/relocalisation/relocaliser.h"
#include "core/relocalisation/vocabulary.h"
#include "core/slam/slam_back_end.h"
#include "core/slam/slam_state.h"
#include "core/submaps/submap.h"
#include "daemon/runtime/bounded_queue.h"
#include "daemon/runtime/worker_pool.h"
#include "daemon/server/daemon_service.h"

namespace wsdf::runtime {

/// One front-end result handed to the back-end: every scan's pose, and for a scan the front-end inserted
/// into its submaps, the pose-graph node it becomes.
struct BackEndScan {
  SensorTime stamp{};
  Pose2D T_local_base;  ///< In the front-end's (local) frame.
  bool inserted = false;
  SlamNode node;  ///< Meaningful when `inserted` (points in the sensor frame, the submaps it went into).
};

/// Options of BackEndWorker.
struct BackEndWorkerOptions {
  /// Scans queued from the front-end; full: the oldest is dropped (the front-end never waits). A dropped
  /// inserted scan is a node the graph never gets (counted in the queue's `dropped`).
  std::size_t queue_capacity = 256;
  /// The SLAM back-end: pose graph, loop closure, optimisation budget.
  SlamBackEndOptions slam;
  /// Resolution of the saved map picture, metres.
  double map_resolution_m = 0.05;
  /// Where maps go (the state directory only).
  std::filesystem::path state_directory;
  /// Nice value of the worker thread (0..19; 0 = as the process): the loop-closure searches and
  /// optimisations yield the CPU to the front-end and io threads under contention (latency,
  /// docs/BENCHMARKS.md 8.5). A SCHED_FIFO front-end preempts it anyway.
  int nice = 10;
  /// Every save also writes the whole SLAM state, `<name>.wsdfstate` (daemon/state/ format, atomically).
  bool save_state = true;
  /// Threads that run the back-end's batches of loop-closure searches, the worker thread included (its
  /// helpers have its nice value); 1: the worker alone. The graph is the same for any count.
  int search_threads = 2;
};

/// Counters of BackEndWorker; readable from any thread.
struct BackEndStats {
  std::atomic<std::uint64_t> poses{0};              ///< Trajectory poses kept (one per scan, ~40 bytes).
  std::atomic<std::uint64_t> nodes{0};              ///< Pose-graph scan nodes.
  std::atomic<std::uint64_t> submaps{0};            ///< Submaps known to the graph.
  std::atomic<std::uint64_t> finished_submaps{0};   ///< Frozen submaps: they hold the map.
  std::atomic<std::uint64_t> recent_scans_kept{0};  ///< Node scans kept until their submaps are finished.
  std::atomic<std::uint64_t> loop_closures_tried{0};
  std::atomic<std::uint64_t> loop_closures_accepted{0};
  std::atomic<std::uint64_t> loop_closures_rejected{0};
  std::atomic<std::uint64_t> appearance_queries{0};  ///< With a loop-closure proposer (else 0).
  std::atomic<std::uint64_t> appearance_proposals{0};
  std::atomic<std::uint64_t> appearance_closures{0};
  std::atomic<std::uint64_t> optimizations{0};
  std::atomic<std::uint64_t> searches_skipped{0};  ///< Loop-closure searches skipped while behind/stopping.
  std::atomic<double> optimization_s_total{0.0};   ///< Ceres' solve time, summed.
  std::atomic<double> work_ms_last{0.0};           ///< Wall time of the last node's back-end work.
  std::atomic<double> work_ms_max{0.0};
  std::atomic<bool> finished{false};  ///< The final optimisation ran (after Close()).
  std::atomic<std::uint64_t> maps_saved{0};
  std::atomic<std::uint64_t> save_failures{0};
  std::atomic<double> last_save_ms{0.0};
  std::atomic<int> nice{0};  ///< The worker thread's nice value in effect.
};

/// The back-end thread: the SLAM back-end (core SlamBackEnd: scan and submap nodes, branch-and-bound loop
/// closure against finished submaps, Ceres pose graph) fed with the front-end's inserted scans as nodes.
/// The front-end thread only queues (Submit never blocks; the queue drops the oldest when full) and reads
/// the correction T_global_local (T_map_local: front-end frame → optimised map frame) under a short lock.
/// Memory: finished submaps hold the map; a node's scan (points and ranges) is kept only until every submap
/// it went into is finished; the trajectory keeps one pose per scan. Saves (on request and at shutdown)
/// render the finished submaps at their optimised poses plus the scans no finished submap holds yet, and
/// write map PGM + YAML + PNG and the TUM trajectory (every scan, at its node's optimised pose) atomically
/// into the state directory, and with `save_state` the SLAM state (`<name>.wsdfstate`, the file a restart
/// loads for localisation mode).
class BackEndWorker {
 public:
  explicit BackEndWorker(const BackEndWorkerOptions& options);
  ~BackEndWorker();
  BackEndWorker(const BackEndWorker&) = delete;
  BackEndWorker& operator=(const BackEndWorker&) = delete;

  /// The front-end's options, saved in the state file (the map shape). Before Start().
  void SetFrontEndOptions(const FrontEndOptions& options) { front_end_options_ = options; }
  /// With a vocabulary, every saved state also carries each submap's description for relocalisation by
  /// appearance (features and bag of words, core/localisation/saved_submap_appearance.h), made once per
  /// finished submap at its first save, so that localisation mode loads the database instead of describing
  /// every submap again. `options`: localisation mode's (their feature options must match for the load to
  /// use the descriptions). Before Start().
  void SetDescriptionVocabulary(std::shared_ptr<const Vocabulary> vocabulary,
                                const RelocaliserOptions& options);
  /// Loop closures proposed by appearance (SlamBackEnd::SetLoopClosureProposer). Before Start.
  void SetLoopClosureProposer(std::shared_ptr<LoopClosureProposer> proposer) {
    slam_.SetLoopClosureProposer(std::move(proposer));
  }
  void Start();
  /// Queues a scan from the front-end (never blocks; see BackEndWorkerOptions::queue_capacity).
  void Submit(BackEndScan&& scan) { scans_.Push(std::move(scan)); }
  /// The latest correction from the front-end's frame to the optimised map frame (identity before the
  /// first optimisation). Any thread; a short lock.
  Pose2D T_global_local() const;
  /// Queues a map save under `name` (validated by the caller) with the map frame re-anchored by
  /// `T_user_map` (set_pose); `done` is called from the worker thread after every scan queued before it.
  /// Refused (done called at once with an error) when the command queue is full or the worker stopped.
  void RequestSave(const std::string& name, const Pose2D& T_user_map, daemon::ReplyCallback done);
  /// No more scans: the worker adds what is queued and runs the final optimisation (bounded by
  /// SlamBackEndOptions' iteration and time budget); saves requested after this see its result.
  void Close() { scans_.Close(); }
  /// Close(), runs the pending saves, and joins the thread.
  void StopAndDrain();

  const QueueCounters& queue_counters() const { return scans_.counters(); }
  const BackEndStats& stats() const { return stats_; }

  /// The state a save writes: every submap the graph knows, with every constraint of the last solution. After
  /// the final optimisation (the front-end has stopped) the submaps themselves; before it the finished ones
  /// and, for each active one (which the front-end is still writing), a copy rebuilt from the kept scans
  /// (the same scans, ranges and poses in the same order: the same cells; a scan the full queue dropped is
  /// missing from the copy as from the graph), so that a save while mapping holds the whole map so far. In
  /// the map frame re-anchored by `T_user_map` (set_pose), as the map picture. Worker thread.
  SlamState ExportState(const Pose2D& T_user_map) const;

  /// Writes `<dir>/<name>.pgm/.yaml/.png` and `<name>.tum`. Pure I/O helper.
  static daemon::ServiceReply SaveMapFiles(const std::filesystem::path& directory, const std::string& name,
                                           const std::vector<StampedPose2D>& trajectory, const MapImage& map);

 private:
  struct SaveRequest {
    std::string name;
    Pose2D T_user_map;
    daemon::ReplyCallback done;
  };
  /// Every scan's pose, tied to the last node at or before it (its correction follows that node's).
  struct PoseRecord {
    double stamp_s;
    Pose2D T_local_base;
    std::optional<std::size_t> last_node;
  };
  /// A node's scan, kept until every submap it went into (ids first..last) is finished.
  struct RecentScan {
    std::size_t node;
    int first_submap_id;
    int last_submap_id;
    std::vector<Eigen::Vector2d> points_sensor;
    std::vector<double> ranges_m;
    Pose2D T_base_sensor;
  };

  void Run();
  void Consume(BackEndScan&& scan);
  void Finish();
  void PublishCounters();
  void Save(const SaveRequest& request);
  /// Adds `<name>.wsdfstate` to a successful reply of SaveMapFiles (or turns it into a failure).
  void SaveState(const SaveRequest& request, daemon::ServiceReply* reply);
  std::vector<StampedPose2D> OptimisedTrajectory(const Pose2D& T_user_map) const;
  MapImage RenderMap(const Pose2D& T_user_map) const;
  /// A frozen copy of the active submap `live` (id and origin are read: constant after construction), made
  /// from the kept scans that went into it.
  std::shared_ptr<const Submap> RebuildActiveSubmap(const Submap& live) const;
  /// The id of the newest finished submap; -1 before the first.
  int last_finished_id() const { return finished_submaps_.empty() ? -1 : finished_submaps_.back()->id(); }

  BackEndWorkerOptions options_;
  FrontEndOptions front_end_options_;
  BoundedQueue<BackEndScan> scans_;
  BoundedQueue<SaveRequest> saves_;
  std::thread thread_;
  // Owned by the worker thread.
  SlamBackEnd slam_;
  std::vector<PoseRecord> records_;
  std::optional<std::size_t> last_node_;
  std::vector<std::shared_ptr<const Submap>> finished_submaps_;
  std::deque<RecentScan> recent_scans_;
  bool finished_ = false;
  std::unique_ptr<Relocaliser> describer_;                // null: states are saved without descriptions
  std::vector<SlamStateSubmapDescription> descriptions_;  // by submap id, of finished submaps
  std::unique_ptr<WorkerPool> search_pool_;               // made on the worker thread; see search_threads
  // Published to other threads.
  mutable std::mutex correction_mutex_;
  Pose2D T_global_local_;
  BackEndStats stats_;
};

}  // namespace wsdf::runtime
