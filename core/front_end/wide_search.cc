#include "core/front_end/wide_search.h"

#include <algorithm>
#include <cassert>

namespace wsdf {
namespace {

BranchAndBoundOptions MatcherOptions(const WideSearchOptions& options, int depth) {
  BranchAndBoundOptions matcher;
  matcher.window_x_m = options.max_window_m;
  matcher.window_y_m = options.max_window_m;
  matcher.window_yaw_rad = options.window_rad;
  matcher.branch_and_bound_depth = depth;
  matcher.min_score = options.min_score;
  matcher.max_range_m = options.max_range_m;
  return matcher;
}

}  // namespace

double WideSearchOptions::WindowM(double step_m) const {
  return std::min(max_window_m, window_base_m + window_per_m * step_m);
}

std::string WideSearchOptions::Validate() const {
  if (!(min_motion_m >= 0.0)) return "wide_search.min_motion_m must be >= 0";
  if (!(min_score > 0.0 && min_score <= 1.0)) return "wide_search.min_score must be in (0, 1]";
  if (!(local_window_m >= 0.0) || !(local_window_rad >= 0.0))
    return "wide_search.local_window_m/rad must be >= 0";
  if (!(window_base_m >= 0.0) || !(window_per_m >= 0.0) || !(max_window_m >= 0.0))
    return "wide_search.window_base_m, window_per_m and max_window_m must be >= 0";
  if (!(window_rad >= 0.0 && window_rad <= 3.141592653589793))
    return "wide_search.window_rad must be in [0, 180] degrees";
  // The depth and the range are the branch and bound's own options.
  if (const std::string error = MatcherOptions(*this, branch_and_bound_depth).Validate(); !error.empty())
    return "wide_search: " + error;
  if (const std::string error = voxel_filter.Validate(); !error.empty()) return "wide_search: " + error;
  return {};
}

WideSearch::WideSearch(const ProbabilityGrid& grid, std::span<const Eigen::Vector2d> points_sensor,
                       const WideSearchOptions& options)
    : grid_(grid),
      options_(options),
      local_matcher_(grid, MatcherOptions(options, 0)),
      points_sensor_(AdaptiveVoxelFilter(options.voxel_filter).Filter(points_sensor)) {
  assert(options.Validate().empty() && !grid.empty());
}

bool WideSearch::Fits(const Pose2D& T_map_sensor) const {
  return local_matcher_
      .MatchInWindow(T_map_sensor, points_sensor_, options_.local_window_m, options_.local_window_m,
                     options_.local_window_rad)
      .found;
}

BranchAndBoundResult WideSearch::Search(const Pose2D& predicted_T_map_sensor, double step_m) const {
  const double window_m = options_.WindowM(step_m);
  const BranchAndBoundScanMatcher matcher(grid_, MatcherOptions(options_, options_.branch_and_bound_depth));
  return matcher.MatchInWindow(predicted_T_map_sensor, points_sensor_, window_m, window_m,
                               options_.window_rad);
}

}  // namespace wsdf
