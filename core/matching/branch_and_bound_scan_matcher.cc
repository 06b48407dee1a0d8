#include "core/matching/branch_and_bound_scan_matcher.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace wsdf {

std::string BranchAndBoundOptions::Validate() const {
  if (!(window_x_m >= 0.0) || !(window_y_m >= 0.0))
    return "branch_and_bound window_x_m/window_y_m must be >= 0";
  if (!(window_yaw_rad >= 0.0)) return "branch_and_bound window_yaw_rad must be >= 0";
  if (branch_and_bound_depth < 0 || branch_and_bound_depth > 15)
    return "branch_and_bound branch_and_bound_depth must be in [0, 15]";
  if (!(min_score >= 0.0 && min_score <= 1.0)) return "branch_and_bound min_score must be in [0, 1]";
  if (!(max_range_m > 0.0)) return "branch_and_bound max_range_m must be > 0";
  return {};
}

// One search: the scan rotated to every angle of the window and discretised to cells, plus counters.
struct BranchAndBoundScanMatcher::Search {
  struct Candidate {
    int angle = 0;  // index into the window's yaw offsets
    int dx = 0;     // offset of the block's first cell, cells
    int dy = 0;
    std::int64_t score = 0;  // sum of the points' (pooled) values
  };

  const PrecomputationGridStack* stack = nullptr;
  Eigen::Vector2i bounds;
  std::vector<std::vector<Eigen::Vector2i>> cells;  // per angle, per point
  BranchAndBoundDiagnostics* diagnostics = nullptr;

  // The candidate's sum, or (when that cannot exceed `prune_at`) a bound ≤ prune_at: either way a candidate
  // is descended exactly when its sum exceeds the best score, so the search is the same as with full sums.
  std::int64_t Score(int depth, int angle, int dx, int dy, std::int64_t prune_at = -1) const {
    const std::int64_t sum =
        stack->SumValues(depth, cells[static_cast<std::size_t>(angle)], {dx, dy}, prune_at);
    ++diagnostics->nodes_visited;
    if (depth == 0) ++diagnostics->leaves_scored;
    return sum;
  }

  static void SortBestFirst(std::vector<Candidate>* candidates) {
    // A total order (score, then indices), so that the search is deterministic.
    std::sort(candidates->begin(), candidates->end(), [](const Candidate& a, const Candidate& b) {
      if (a.score != b.score) return a.score > b.score;
      if (a.angle != b.angle) return a.angle < b.angle;
      if (a.dx != b.dx) return a.dx < b.dx;
      return a.dy < b.dy;
    });
  }

  // Depth-first over `candidates` (all at `depth`, sorted best first); `best` holds the best leaf so far and
  // its score is the bound: a block whose upper bound does not exceed it is pruned.
  void Descend(int depth, const std::vector<Candidate>& candidates, Candidate* best) const {
    for (const Candidate& candidate : candidates) {
      if (candidate.score <= best->score) return;  // sorted: the rest cannot win either
      if (depth == 0) {
        *best = candidate;
        return;
      }
      const int child_depth = depth - 1, step = 1 << child_depth;
      std::vector<Candidate> children;
      children.reserve(4);
      for (int oy = 0; oy <= step; oy += step) {
        for (int ox = 0; ox <= step; ox += step) {
          const int dx = candidate.dx + ox, dy = candidate.dy + oy;
          if (dx > bounds.x() || dy > bounds.y()) continue;
          children.push_back(
              {candidate.angle, dx, dy, Score(child_depth, candidate.angle, dx, dy, best->score)});
        }
      }
      SortBestFirst(&children);
      Descend(child_depth, children, best);
    }
  }
};

BranchAndBoundScanMatcher::BranchAndBoundScanMatcher(const ProbabilityGrid& grid,
                                                     const BranchAndBoundOptions& options)
    : options_(options),
      geometry_(grid.resolution_m()),
      grid_origin_cell_(grid.origin_cell()),
      grid_size_cells_(grid.size_cells()),
      stack_(grid, options.branch_and_bound_depth) {
  assert(options.Validate().empty());
}

BranchAndBoundResult BranchAndBoundScanMatcher::Match(const Pose2D& initial_T_map_sensor,
                                                      std::span<const Eigen::Vector2d> points_sensor) const {
  return MatchInWindow(initial_T_map_sensor, points_sensor, options_.window_x_m, options_.window_y_m,
                       options_.window_yaw_rad);
}

BranchAndBoundResult BranchAndBoundScanMatcher::MatchInWindow(const Pose2D& initial_T_map_sensor,
                                                              std::span<const Eigen::Vector2d> points_sensor,
                                                              double window_x_m, double window_y_m,
                                                              double window_yaw_rad) const {
  return Run(MakeWindow(initial_T_map_sensor, points_sensor, window_x_m, window_y_m, window_yaw_rad),
             points_sensor, /*exhaustive=*/false);
}

BranchAndBoundResult BranchAndBoundScanMatcher::MatchExhaustive(
    const Pose2D& initial_T_map_sensor, std::span<const Eigen::Vector2d> points_sensor) const {
  return Run(MakeWindow(initial_T_map_sensor, points_sensor, options_.window_x_m, options_.window_y_m,
                        options_.window_yaw_rad),
             points_sensor, /*exhaustive=*/true);
}

BranchAndBoundResult BranchAndBoundScanMatcher::MatchFullWindow(
    std::span<const Eigen::Vector2d> points_sensor) const {
  const double r = geometry_.resolution_m();
  const Eigen::Vector2d half_extent_m = 0.5 * r * grid_size_cells_.cast<double>();
  const Eigen::Vector2d center_m = grid_origin_cell_.cast<double>() * r + half_extent_m;
  return Run(MakeWindow(Pose2D(center_m, 0.0), points_sensor, half_extent_m.x(), half_extent_m.y(),
                        std::numbers::pi),
             points_sensor, /*exhaustive=*/false);
}

BranchAndBoundResult BranchAndBoundScanMatcher::MatchFullWindowAtRotations(
    std::span<const Eigen::Vector2d> points_sensor, std::span<const double> yaws_rad,
    double window_yaw_rad) const {
  const double r = geometry_.resolution_m();
  const Eigen::Vector2d half_extent_m = 0.5 * r * grid_size_cells_.cast<double>();
  const Eigen::Vector2d center_m = grid_origin_cell_.cast<double>() * r + half_extent_m;
  // One window around the first rotation gives the angular step; the others are the same offsets shifted.
  Window window = MakeWindow(Pose2D(center_m, 0.0), points_sensor, half_extent_m.x(), half_extent_m.y(),
                             std::min(window_yaw_rad, std::numbers::pi - 1e-9));
  const std::vector<double> offsets = window.yaw_offsets_rad;
  window.yaw_offsets_rad.clear();
  for (const double yaw : yaws_rad)
    for (const double offset : offsets) window.yaw_offsets_rad.push_back(yaw + offset);
  if (window.yaw_offsets_rad.empty()) return {};
  return Run(window, points_sensor, /*exhaustive=*/false);
}

BranchAndBoundScanMatcher::Window BranchAndBoundScanMatcher::MakeWindow(
    const Pose2D& center, std::span<const Eigen::Vector2d> points, double window_x_m, double window_y_m,
    double window_yaw_rad) const {
  const double r = geometry_.resolution_m();
  Window window;
  window.center = center;
  window.bounds_cells = Eigen::Vector2i(static_cast<int>(std::ceil(window_x_m / r)),
                                        static_cast<int>(std::ceil(window_y_m / r)));
  double d_max_m = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const double range_m = p.norm();
    if (range_m <= options_.max_range_m) d_max_m = std::max(d_max_m, range_m);
  }
  // Eq. (19): the step at which the farthest point moves by at most one cell.
  const double cosine = d_max_m > 0.0 ? 1.0 - r * r / (2.0 * d_max_m * d_max_m) : -1.0;
  const double step_rad = std::acos(std::clamp(cosine, -1.0, 1.0));
  if (window_yaw_rad >= std::numbers::pi) {
    const int count = std::max(1, static_cast<int>(std::ceil(2.0 * std::numbers::pi / step_rad)));
    for (int k = 0; k < count; ++k) window.yaw_offsets_rad.push_back(2.0 * std::numbers::pi * k / count);
  } else {
    const int half = static_cast<int>(std::ceil(window_yaw_rad / step_rad));
    for (int k = -half; k <= half; ++k) window.yaw_offsets_rad.push_back(k * step_rad);
  }
  window.angular_step_rad = window.yaw_offsets_rad.size() > 1
                                ? std::abs(window.yaw_offsets_rad[1] - window.yaw_offsets_rad[0])
                                : step_rad;
  return window;
}

BranchAndBoundResult BranchAndBoundScanMatcher::Run(const Window& window,
                                                    std::span<const Eigen::Vector2d> points_sensor,
                                                    bool exhaustive) const {
  BranchAndBoundResult result;
  BranchAndBoundDiagnostics& diagnostics = result.diagnostics;
  Search search;
  search.stack = &stack_;
  search.bounds = window.bounds_cells;
  search.diagnostics = &diagnostics;

  std::vector<Eigen::Vector2d> points;
  points.reserve(points_sensor.size());
  for (const Eigen::Vector2d& p : points_sensor) {
    if (p.allFinite() && p.norm() <= options_.max_range_m) points.push_back(p);
  }
  const int angles = static_cast<int>(window.yaw_offsets_rad.size());
  diagnostics.points = points.size();
  diagnostics.angles = window.yaw_offsets_rad.size();
  diagnostics.angular_step_rad = window.angular_step_rad;
  diagnostics.linear_bounds_cells = window.bounds_cells;
  const Eigen::Vector2i span = 2 * window.bounds_cells + Eigen::Vector2i::Ones();
  diagnostics.candidates =
      diagnostics.angles * static_cast<std::size_t>(span.x()) * static_cast<std::size_t>(span.y());
  if (points.empty()) return result;

  search.cells.resize(window.yaw_offsets_rad.size());
  for (int a = 0; a < angles; ++a) {
    const Pose2D rotated(window.center.translation(),
                         window.center.yaw() + window.yaw_offsets_rad[static_cast<std::size_t>(a)]);
    std::vector<Eigen::Vector2i>& cells = search.cells[static_cast<std::size_t>(a)];
    cells.reserve(points.size());
    for (const Eigen::Vector2d& p : points) cells.push_back(geometry_.CellOf(rotated * p));
  }

  // The best leaf must exceed this: scores at least ⌈min_score · 255 · n⌉ are accepted.
  const double max_sum = 255.0 * static_cast<double>(points.size());
  Search::Candidate best{0, 0, 0, static_cast<std::int64_t>(std::ceil(options_.min_score * max_sum)) - 1};
  const std::int64_t threshold = best.score;
  const Eigen::Vector2i& b = window.bounds_cells;
  if (exhaustive) {
    for (int a = 0; a < angles; ++a) {
      for (int dy = -b.y(); dy <= b.y(); ++dy) {
        for (int dx = -b.x(); dx <= b.x(); ++dx) {
          const std::int64_t score = search.Score(0, a, dx, dy);
          if (score > best.score) best = {a, dx, dy, score};
        }
      }
    }
  } else {
    const int depth = stack_.max_depth(), step = 1 << depth;
    std::vector<Search::Candidate> top;
    for (int a = 0; a < angles; ++a) {
      for (int dy = -b.y(); dy <= b.y(); dy += step) {
        for (int dx = -b.x(); dx <= b.x(); dx += step)
          top.push_back({a, dx, dy, search.Score(depth, a, dx, dy, threshold)});
      }
    }
    Search::SortBestFirst(&top);
    search.Descend(depth, top, &best);
  }
  if (best.score <= threshold) return result;
  result.found = true;
  result.score = static_cast<double>(best.score) / max_sum;
  const double r = geometry_.resolution_m();
  result.T_map_sensor =
      Pose2D(window.center.translation() + r * Eigen::Vector2d(best.dx, best.dy),
             window.center.yaw() + window.yaw_offsets_rad[static_cast<std::size_t>(best.angle)]);
  return result;
}

}  // namespace wsdf
