#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace wsdf {

struct AdaptiveVoxelFilterOptions {
  /// The largest voxel edge tried, metres; 0 turns the filter off (every point is kept).
  double max_length_m = 0.9;
  /// Keep at least this many points: the voxel edge shrinks (binary search) until this many survive.
  std::size_t min_num_points = 100;

  bool enabled() const { return max_length_m > 0.0; }
  std::string Validate() const;
};

/// Cartographer's adaptive voxel filter in 2D: keeps the first point (in input order) of every occupied
/// square voxel, with the largest voxel edge ≤ max_length_m that still keeps min_num_points (found by
/// binary search down to 1 % of max_length_m); non-finite points and points beyond 10⁹ voxels are dropped.
/// Fewer points make each branch-and-bound score cheaper; the refinement still uses the whole scan.
/// Deterministic; pure computation.
class AdaptiveVoxelFilter {
 public:
  explicit AdaptiveVoxelFilter(const AdaptiveVoxelFilterOptions& options);

  std::vector<Eigen::Vector2d> Filter(std::span<const Eigen::Vector2d> points) const;
  /// One voxel size: the first point of each occupied voxel of edge `length_m` (> 0).
  static std::vector<Eigen::Vector2d> FilterWithLength(std::span<const Eigen::Vector2d> points,
                                                       double length_m);

 private:
  AdaptiveVoxelFilterOptions options_;
};

}  // namespace wsdf
