#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "core/front_end/front_end.h"
#include "core/slam/slam_back_end.h"
#include "core/slam/slam_state.h"

namespace wsdf {

struct SlamSystemOptions {
  /// The front-end; its submaps are forced on (scans_per_submap below when the front-end's is 0).
  FrontEndOptions front_end;
  SlamBackEndOptions back_end;
  /// Each submap holds at least this many scans and this much path (SubmapOptions), up to the cap. 120 scans
  /// were chosen on intel (ATE 9.9 m with 60, 7.4 m with 120). A path of 40-70 m with 30 scans is better on
  /// the drifting logs but not the default (no loop closure in the CSAIL prefix test, and CSAIL
  /// relocalisation makes one wrong match): docs/BENCHMARKS.md §9.5.
  int default_scans_per_submap = 120;
  double default_submap_min_path_length_m = 0.0;
  int default_max_scans_per_submap = 600;
  /// ... but a submap finishes once it spans 40 m of path (with at least 10 scans): on intel and aces, whose
  /// scans are ~0.5-1 m apart, 120 scans spanned 66-88 m, and the drift inside one rigid submap stayed in
  /// the map. 40 m: the 33 drifting logs 24 → 29 below 0.5 m ATE, 18 held-out ones 13 → 15; CSAIL and
  /// freiburg-079 (120 scans span ~24 m) are unchanged (docs/BENCHMARKS.md §9.9).
  double default_submap_max_path_length_m = 40.0;
  int default_min_scans_per_submap = 10;

  std::string Validate() const;
};

/// What SlamSystem::AddScan returns for one scan.
struct SlamScanResult {
  FrontEndResult front_end;  ///< Poses in the front-end's local frame.
  Pose2D T_global_base;      ///< The same pose with the latest back-end correction applied.
  /// Index of the pose-graph node this scan became (inserted scans only).
  std::optional<std::size_t> node;
};

/// The whole SLAM system (the facade for the daemon and the tools): the front-end matches every scan against
/// its active submap, each inserted scan becomes a node of the back-end, and the back-end's correction
/// T_global_local maps front-end poses to the optimised global frame. AddScan() is fast (front-end only) and
/// only queues back-end work; DoBackEndWork() does the slow part. Offline, call both on one thread for
/// deterministic results; the daemon may call DoBackEndWork() from its worker thread under a mutex it owns.
/// Pure computation. Not thread-safe.
class SlamSystem {
 public:
  explicit SlamSystem(const SlamSystemOptions& options);

  std::optional<SlamScanResult> AddScan(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base);
  /// Runs the queued back-end work (constraint search, optimisation when due); returns the nodes processed.
  std::size_t DoBackEndWork() { return back_end_.ProcessQueue(); }
  /// Finishes the queue and optimises once more (end of an offline run).
  void Finish() { back_end_.Finish(); }

  const Pose2D& T_global_local() const { return back_end_.T_global_local(); }
  /// The map for saving or for localisation (Localiser): call after Finish(). Every submap is in it, the
  /// active ones too (nothing writes them after Finish()); they are frozen from then on.
  SlamState ExportState() const;
  const FrontEnd& front_end() const { return front_end_; }
  const SlamBackEnd& back_end() const { return back_end_; }
  SlamBackEnd& mutable_back_end() { return back_end_; }

  /// The front-end options with submaps on (the default_* submap options when the front-end's are off); the
  /// daemon builds its front-end with them too.
  static FrontEndOptions WithSubmaps(const SlamSystemOptions& options);
  /// The pose-graph node of a scan the front-end inserted (`result.inserted`): its stamp, local pose,
  /// odometry, filtered points and the submaps it went into. For callers that run the front-end and the
  /// back-end apart (the daemon, the pipelined offline runner), so that every node is made the same way.
  static SlamNode MakeNode(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base,
                           const FrontEndResult& result, const FrontEndOptions& front_end_options);

 private:
  FrontEnd front_end_;
  SlamBackEnd back_end_;
  std::size_t nodes_ = 0;
};

}  // namespace wsdf
