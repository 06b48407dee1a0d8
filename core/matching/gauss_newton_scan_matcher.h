#pragma once

#include <cstddef>
#include <span>
#include <string>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/match_prior.h"
#include "core/matching/scan_match_result.h"
#include "core/matching/scan_residual_field.h"

namespace wsdf {

struct GaussNewtonOptions {
  /// Iterations at each coarse level and at the finest level (Hector SLAM uses 3 and 5).
  int coarse_iterations = 3;
  int fine_iterations = 5;
  /// A step's rotation is clamped to ±this, radians (as in Hector's ScanMatcher).
  double max_rotation_step_rad = 0.2;
  /// Stop when the step ‖h‖ falls below this.
  double step_tolerance = 1e-6;
  std::size_t min_points_in_map = 20;

  std::string Validate() const;
};

/// The Hector SLAM baseline matcher (Kohlbrecher et al. 2011): plain Gauss–Newton on Σ(1 − M(Sᵢ(q)))² over
/// an occupancy grid, q ← q − H⁻¹g, a fixed number of iterations per level. Stateless apart from its options;
/// thread-compatible.
class GaussNewtonScanMatcher {
 public:
  explicit GaussNewtonScanMatcher(const GaussNewtonOptions& options);

  /// With `prior` (if any) added to the cost; the result's costs and covariance are the scan's alone.
  ScanMatchResult Match(const ScanResidualField& field, std::span<const Eigen::Vector2d> points_sensor,
                        const Pose2D& initial_T_map_sensor, int iterations,
                        const MatchPrior* prior = nullptr) const;

 private:
  GaussNewtonOptions options_;
};

}  // namespace wsdf
