#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/common/pose2d.h"
#include "core/relocalisation/query_map_builder.h"
#include "core/relocalisation/relocaliser.h"
#include "core/slam/slam_state.h"
#include "core/slam/slam_system.h"
#include "core/submaps/submap.h"
#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf {

/// A map to relocalise in, built from a log: the submaps finished in its first half (by time) at their
/// global poses, and every scan's reference pose (the run's own estimate: optimised with --slam).
struct ReferenceRun {
  std::vector<std::pair<std::shared_ptr<const Submap>, Pose2D>> map_submaps;  ///< (submap, T_global_grid)
  /// By log scan index; has_pose[i] = 0 where the scan was dropped. (Not std::optional<Pose2D>: GCC 12 -O3
  /// reports a false -Wnull-dereference on vectors of it.)
  std::vector<Pose2D> T_global_base;
  std::vector<std::uint8_t> has_pose;
  std::size_t first_half_end = 0;  ///< Index of the first scan of the second half.
  /// The scan that finished the last map submap: later first-half scans are only in unfinished submaps, so
  /// the map covers the first half's trajectory up to here.
  std::size_t map_scans_end = 0;
};

/// With `slam`, runs SlamSystem over the whole log (synchronously, deterministic) and takes the optimised
/// poses; else the front-end with submaps alone (poses and submaps in its local frame).
ReferenceRun BuildReferenceRun(const carmen::CarmenLog& log, const SlamSystemOptions& options, bool slam,
                               std::size_t max_scans);

/// The same from a state saved by `wsdf-offline --slam --save-state` over the same log (no SLAM run here):
/// reference poses are the saved nodes' optimised poses (scans without a node have none), the map is the
/// submaps whose `scans_per_submap` nodes all lie in the first half.
ReferenceRun ReferenceRunFromState(const carmen::CarmenLog& log, const SlamState& state);

struct RelocBenchOptions {
  std::size_t query_every = 5;         ///< Every k-th scan of the second half ...
  double max_distance_to_map_m = 1.0;  ///< ... whose pose lies this close to the first half's trajectory.
  std::size_t window_scans = 20;       ///< Scans of the query's local map (CSAIL: ~4.3 s).
  std::size_t brute_force_every = 0;   ///< Brute force on every n-th query (0 = never).
  std::size_t max_queries = 0;         ///< 0 = all.
  Pose2D T_base_sensor;                ///< To compare relocalised sensor poses with base poses.
};

struct QueryOutcome {
  std::size_t scan = 0;
  RelocalisationResult result;
  double error_m = -1.0;  ///< Against the reference (accepted only; −1 otherwise).
  double error_deg = -1.0;
  bool has_reference = false;
  Pose2D reference;       ///< The reference base pose (meaningful when has_reference).
  double cpu_ms = 0.0;    ///< CPU time of the relocalisation on its thread (the machine may be shared).
  double build_ms = 0.0;  ///< Building the query's local map (not part of the relocalisation time).
  std::optional<RelocalisationResult> brute_force;
  double brute_error_m = -1.0;
  double brute_error_deg = -1.0;
};

/// The query scans: every k-th of the second half within the distance of the first half's trajectory (its
/// part covered by the map's finished submaps, up to map_scans_end).
std::vector<std::size_t> SelectQueries(const ReferenceRun& run, const RelocBenchOptions& options);

/// The window of scans ending at `scan` for the query map builder.
std::vector<QueryMapBuilder::Scan> QueryWindow(const carmen::CarmenLog& log, std::size_t scan,
                                               std::size_t window_scans);

/// Relocalises each query scan with no prior and compares with the reference pose.
std::vector<QueryOutcome> RunQueries(const carmen::CarmenLog& log, const ReferenceRun& run,
                                     const std::vector<std::size_t>& queries, const Relocaliser& relocaliser,
                                     const QueryMapBuilder& builder, const RelocBenchOptions& options);

}  // namespace wsdf
