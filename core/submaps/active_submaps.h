#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/map/occupancy_grid.h"
#include "core/matching/scan_to_map_matcher.h"
#include "core/submaps/submap.h"

namespace wsdf {

struct SubmapOptions {
  /// Inserted scans per submap. Two submaps are active and overlap by half: each scan goes into both, a new
  /// submap starts when the newer one holds half of this, and the older one is finished when it holds all of
  /// it. The front-end matches against the older (fuller) one. 0 disables submaps (one map that grows
  /// forever: the front-end-only mode).
  int scans_per_submap = 0;
  /// With this > 0 a submap also needs this much path (the distance between its scans' positions, summed)
  /// before it finishes, and half of it before the next one starts: where scans come densely (a slow robot,
  /// a short motion filter) a submap still spans enough of the world that the front-end does not drift
  /// from one submap switch to the next. 0: scans alone decide.
  double min_path_length_m = 0.0;
  /// ... but a submap finishes at this many scans whatever its path (a robot that stands still keeps
  /// inserting on the motion filter's time limit). Used only with min_path_length_m > 0; >= scans_per_submap.
  int max_scans_per_submap = 600;
  /// With this > 0 a submap also finishes once it spans this much path (and the next one starts at half of
  /// it), even with fewer than scans_per_submap scans, as long as it holds min_scans_per_submap: where scans
  /// come ~1 m apart, 120 scans span ~90 m of corridor, and the drift inside one rigid submap is what the
  /// pose graph cannot bend. 0: no limit. >= min_path_length_m; min_scans_per_submap >= 2 (above
  /// scans_per_submap it never binds: the count finishes the submap first).
  double max_path_length_m = 0.0;
  int min_scans_per_submap = 10;
  /// The occupancy grid kept per submap for branch-and-bound loop closure.
  OccupancyGridOptions grid;

  bool enabled() const { return scans_per_submap > 0; }
  std::string Validate() const;
};

/// What happened when a scan was inserted.
struct SubmapInsertion {
  /// The submaps the scan went into, oldest first (they may still be active: read them only on this thread).
  std::vector<std::shared_ptr<const Submap>> submaps;
  /// The submap that this insertion completed, if any; frozen from now on.
  std::shared_ptr<const Submap> finished;
};

/// The two overlapping active submaps of the front-end (as in Cartographer's 2D ActiveSubmaps). Not
/// thread-safe: one thread inserts; finished submaps may be handed to any thread.
class ActiveSubmaps {
 public:
  using MatcherFactory = std::function<std::unique_ptr<ScanToMapMatcher>()>;
  ActiveSubmaps(const SubmapOptions& options, MatcherFactory make_matcher);

  /// The map to match the next scan against; nullptr before the first insertion.
  const ScanToMapMatcher* matching_map() const;
  /// The submap whose map that is (its occupancy grid too); nullptr before the first insertion.
  const Submap* matching_submap() const;

  SubmapInsertion Insert(std::span<const Eigen::Vector2d> points_sensor, std::span<const double> ranges_m,
                         const Pose2D& T_local_sensor);

  /// Bytes of the active submaps.
  std::size_t MemoryBytes() const;
  int num_submaps_created() const { return next_id_; }

 private:
  SubmapOptions options_;
  MatcherFactory make_matcher_;
  // Whether `submap` holds 1/divisor of a submap's scans and path (1: finish it; 2: start the next one).
  bool Holds(const Submap& submap, int divisor) const;

  std::vector<std::shared_ptr<Submap>> submaps_;  // oldest first, at most two
  int next_id_ = 0;
};

}  // namespace wsdf
