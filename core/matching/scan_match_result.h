#pragma once

#include <cstddef>
#include <string_view>

#include <Eigen/Core>

#include "core/common/pose2d.h"

namespace wsdf {

/// Why a scan matcher stopped.
enum class MatchTermination {
  kStepTooSmall,      ///< Converged: the step fell below the tolerance.
  kGradientTooSmall,  ///< Converged: the gradient vanished.
  kMaxIterations,     ///< Ran out of iterations (the result is still the best pose found).
  kTooFewPoints,      ///< Too few scan points on known map cells: the pose was not changed.
  kDampingOverflow,   ///< LM: no step decreased the cost even with huge damping (at a minimum).
  kSingular,          ///< GN: the normal equations were singular.
};

std::string_view ToString(MatchTermination termination);

/// The outcome of matching one scan at one map resolution (or over the whole pyramid).
struct ScanMatchResult {
  Pose2D T_map_sensor;
  /// Covariance of (x, y, θ) from the final normal equations: σ²·(JᵀJ)⁻¹ with σ² = 2·cost / (n − 3).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int iterations = 0;
  /// Costs ½Σρ(rᵢ) at the initial guess and at the result, both on the finest map level.
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::size_t points_in_map = 0;
  MatchTermination termination = MatchTermination::kTooFewPoints;

  bool usable() const { return termination != MatchTermination::kTooFewPoints; }
};

/// σ²·H⁻¹ for normal equations H of `points` residuals with total cost `cost` (½Σr²); a large diagonal when
/// H is singular.
Eigen::Matrix3d CovarianceFromNormalEquations(const Eigen::Matrix3d& H, double cost, std::size_t points);

}  // namespace wsdf
