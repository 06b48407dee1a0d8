#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/precomputation_grid_stack.h"
#include "core/matching/probability_grid.h"

namespace wsdf {

struct BranchAndBoundOptions {
  /// Half-widths of the search window around the initial pose: x and y in [−w, +w] metres, yaw in
  /// [−w_θ, +w_θ] radians (the paper's w_x, w_y, w_θ; Cartographer's linear/angular_search_window).
  double window_x_m = 7.0;
  double window_y_m = 7.0;
  double window_yaw_rad = 0.5235987755982988;  // 30°
  /// Depth of the tree: the coarsest candidates cover 2^depth × 2^depth cells.
  int branch_and_bound_depth = 7;
  /// A match is accepted only if its score (mean probability of the points' cells, in [0, 1]) is at least
  /// this.
  double min_score = 0.55;
  /// Points farther than this from the sensor are ignored, metres (they make δθ tiny); also caps d_max.
  double max_range_m = 30.0;

  std::string Validate() const;
};

/// Counters of one search, for logs and benchmarks. Wall time is measured by the callers.
struct BranchAndBoundDiagnostics {
  std::size_t points = 0;                                         ///< Scan points used.
  std::size_t angles = 0;                                         ///< Discretised rotations of the scan.
  double angular_step_rad = 0.0;                                  ///< δθ = arccos(1 − r²/(2·d_max²)).
  Eigen::Vector2i linear_bounds_cells = Eigen::Vector2i::Zero();  ///< Offsets searched: [−b, +b] cells.
  std::size_t candidates = 0;     ///< Poses in the window (angles × offsets): what exhaustive search scores.
  std::size_t nodes_visited = 0;  ///< Tree nodes whose score or bound was computed (leaves included).
  std::size_t leaves_scored = 0;  ///< Full-resolution candidates scored.
};

struct BranchAndBoundResult {
  bool found = false;   ///< The best score reached `min_score`.
  Pose2D T_map_sensor;  ///< Best pose found (meaningful only when `found`).
  double score = 0.0;   ///< Its score, mean probability in [0, 1] (0 when nothing reached min_score).
  BranchAndBoundDiagnostics diagnostics;
};

/// Branch-and-bound correlative scan matching (Hess et al. 2016, the paper's eqs. (19)–(26); Cartographer's
/// FastCorrelativeScanMatcher2D): the window is discretised into rotations of the scan δθ apart and offsets
/// of one cell; a depth-first search over a tree of offset blocks scores each block's upper bound on the
/// max-pooled grid of its size, visits children best first and prunes every block whose bound cannot beat the
/// best score found. The result is the exact optimum of the discretised search (the same score as exhaustive
/// search). Builds its PrecomputationGridStack once; Match is const and thread-safe.
class BranchAndBoundScanMatcher {
 public:
  BranchAndBoundScanMatcher(const ProbabilityGrid& grid, const BranchAndBoundOptions& options);

  /// Searches the window of the options around `initial_T_map_sensor` for sensor-frame points.
  BranchAndBoundResult Match(const Pose2D& initial_T_map_sensor,
                             std::span<const Eigen::Vector2d> points_sensor) const;
  /// The same with a window of its own (±window_x_m, ±window_y_m, ±window_yaw_rad) instead of the options'.
  BranchAndBoundResult MatchInWindow(const Pose2D& initial_T_map_sensor,
                                     std::span<const Eigen::Vector2d> points_sensor, double window_x_m,
                                     double window_y_m, double window_yaw_rad) const;
  /// Searches the whole grid at every rotation (relocalisation: no initial guess).
  BranchAndBoundResult MatchFullWindow(std::span<const Eigen::Vector2d> points_sensor) const;
  /// Searches the whole grid only at the rotations within ±window_yaw_rad of each of `yaws_rad`
  /// (relocalisation with rotation candidates, e.g. from the directions of the walls).
  BranchAndBoundResult MatchFullWindowAtRotations(std::span<const Eigen::Vector2d> points_sensor,
                                                  std::span<const double> yaws_rad,
                                                  double window_yaw_rad) const;
  /// Scores every candidate of the same discretised window as Match (a reference for tests and benchmarks).
  BranchAndBoundResult MatchExhaustive(const Pose2D& initial_T_map_sensor,
                                       std::span<const Eigen::Vector2d> points_sensor) const;

  const BranchAndBoundOptions& options() const { return options_; }
  const PrecomputationGridStack& precomputation() const { return stack_; }
  std::size_t MemoryBytes() const { return stack_.MemoryBytes(); }

 private:
  struct Window {
    Pose2D center;  ///< Initial pose: the centre of the window.
    Eigen::Vector2i bounds_cells;
    std::vector<double> yaw_offsets_rad;
    double angular_step_rad = 0.0;
  };
  struct Search;  // One search's discretised scans and counters (defined in the .cc).

  Window MakeWindow(const Pose2D& center, std::span<const Eigen::Vector2d> points, double window_x_m,
                    double window_y_m, double window_yaw_rad) const;
  BranchAndBoundResult Run(const Window& window, std::span<const Eigen::Vector2d> points_sensor,
                           bool exhaustive) const;

  BranchAndBoundOptions options_;
  GridGeometry geometry_;
  Eigen::Vector2i grid_origin_cell_;
  Eigen::Vector2i grid_size_cells_;
  PrecomputationGridStack stack_;
};

}  // namespace wsdf
