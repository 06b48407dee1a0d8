#include "core/matching/adaptive_voxel_filter.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <utility>

namespace wsdf {
namespace {

constexpr double kMaxIndex = 1e9;  // |voxel index| < 2^30: the key below cannot overflow

}  // namespace

std::string AdaptiveVoxelFilterOptions::Validate() const {
  if (!(max_length_m >= 0.0)) return "voxel filter max_length_m must be >= 0";
  return {};
}

AdaptiveVoxelFilter::AdaptiveVoxelFilter(const AdaptiveVoxelFilterOptions& options) : options_(options) {
  assert(options.Validate().empty());
}

std::vector<Eigen::Vector2d> AdaptiveVoxelFilter::FilterWithLength(std::span<const Eigen::Vector2d> points,
                                                                   double length_m) {
  assert(length_m > 0.0);
  // (voxel key, input index), sorted: the first point of each voxel in input order survives, and the
  // survivors keep the input order.
  std::vector<std::pair<std::int64_t, std::size_t>> keyed;
  keyed.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& p = points[i];
    // Non-finite points, and points so far out that their voxel index would not fit, are dropped.
    if (!p.allFinite() || std::abs(p.x()) / length_m > kMaxIndex || std::abs(p.y()) / length_m > kMaxIndex)
      continue;
    const auto x = static_cast<std::int64_t>(std::floor(p.x() / length_m));
    const auto y = static_cast<std::int64_t>(std::floor(p.y() / length_m));
    keyed.emplace_back(x * 4294967311LL + y, i);  // a prime stride: distinct for |x|, |y| < 2^31
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k == 0 || keyed[k].first != keyed[k - 1].first) kept.push_back(keyed[k].second);
  }
  std::sort(kept.begin(), kept.end());
  std::vector<Eigen::Vector2d> filtered;
  filtered.reserve(kept.size());
  for (const std::size_t i : kept) filtered.push_back(points[i]);
  return filtered;
}

std::vector<Eigen::Vector2d> AdaptiveVoxelFilter::Filter(std::span<const Eigen::Vector2d> points) const {
  if (!options_.enabled() || points.size() <= options_.min_num_points)
    return std::vector<Eigen::Vector2d>(points.begin(), points.end());
  std::vector<Eigen::Vector2d> coarse = FilterWithLength(points, options_.max_length_m);
  if (coarse.size() >= options_.min_num_points) return coarse;
  // Binary search for the largest edge that keeps min_num_points: `fine_m` always keeps enough, `coarse_m`
  // never does.
  double coarse_m = options_.max_length_m, fine_m = 0.01 * options_.max_length_m;
  std::vector<Eigen::Vector2d> best = FilterWithLength(points, fine_m);
  if (best.size() < options_.min_num_points) return best;
  for (int i = 0; i < 8; ++i) {
    const double mid_m = 0.5 * (coarse_m + fine_m);
    std::vector<Eigen::Vector2d> candidate = FilterWithLength(points, mid_m);
    if (candidate.size() >= options_.min_num_points) {
      fine_m = mid_m;
      best = std::move(candidate);
    } else {
      coarse_m = mid_m;
    }
  }
  return best;
}

}  // namespace wsdf
