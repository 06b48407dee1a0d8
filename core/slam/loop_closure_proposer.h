#pragma once

#include <memory>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/submaps/submap.h"

namespace wsdf {

/// A place where a loop closure may be: the submap and the scan's global pose in it, for the back-end to
/// verify with its own search (a small window around the pose, its own minimum score and refinement).
struct LoopClosureProposal {
  int submap_id = -1;
  Pose2D T_global_sensor;
  double score = 0.0;  ///< The proposer's own match score, for logs.
};

/// Proposes loop closures by appearance, wherever the back-end's estimate has drifted to: the paper's
/// bag-of-words lookup over the finished submaps (core/relocalisation/ implements it; core/slam/ knows only
/// this interface, so that the back-end does not link OpenCV). The back-end calls it on its own thread, one
/// call at a time, in node order, so that offline runs stay deterministic.
class LoopClosureProposer {
 public:
  virtual ~LoopClosureProposer() = default;

  /// Adds a finished submap to the database, its grid frame at `T_global_grid` (submaps arrive in the
  /// order they finished).
  virtual void AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid) = 0;
  /// The optimised pose of a submap already added.
  virtual void SetSubmapPose(int submap_id, const Pose2D& T_global_grid) = 0;
  /// Looks `query` (a submap just finished, not yet added) up among the added submaps; the sensor of
  /// `points_sensor` sits at `T_grid_sensor` in the query's grid frame. An answer only when one place is
  /// accepted, never when two places score alike.
  virtual std::optional<LoopClosureProposal> Propose(std::shared_ptr<const Submap> query,
                                                     const Pose2D& T_grid_sensor,
                                                     std::span<const Eigen::Vector2d> points_sensor) = 0;
};

}  // namespace wsdf
