#include "core/matching/gauss_newton_scan_matcher.h"

#include <algorithm>
#include <cassert>

#include <Eigen/LU>

#include "core/matching/robust_loss.h"
#include "core/matching/scan_normal_equations.h"

namespace wsdf {

std::string GaussNewtonOptions::Validate() const {
  if (coarse_iterations < 1 || fine_iterations < 1) return "gn iterations must be >= 1";
  if (!(max_rotation_step_rad > 0.0)) return "gn.max_rotation_step_rad must be > 0";
  if (!(step_tolerance >= 0.0)) return "gn.step_tolerance must be >= 0";
  return {};
}

GaussNewtonScanMatcher::GaussNewtonScanMatcher(const GaussNewtonOptions& options) : options_(options) {
  assert(options.Validate().empty());
}

ScanMatchResult GaussNewtonScanMatcher::Match(const ScanResidualField& field,
                                              std::span<const Eigen::Vector2d> points_sensor,
                                              const Pose2D& initial_T_map_sensor, int iterations,
                                              const MatchPrior* prior) const {
  const RobustLoss squared;  // Hector minimises plain squares
  ScanMatchResult result;
  result.T_map_sensor = initial_T_map_sensor;
  ScanNormalEquations eq = BuildScanNormalEquations(field, points_sensor, initial_T_map_sensor, squared);
  result.initial_cost = eq.cost;
  if (prior != nullptr) prior->AddTo(initial_T_map_sensor, &eq);
  result.termination = MatchTermination::kMaxIterations;
  if (eq.points_in_map < options_.min_points_in_map) {
    result.termination = MatchTermination::kTooFewPoints;
  }
  for (; result.termination == MatchTermination::kMaxIterations && result.iterations < iterations;
       ++result.iterations) {
    Eigen::Matrix3d inverse;
    bool invertible = false;
    double determinant = 0.0;
    eq.H.computeInverseAndDetWithCheck(inverse, determinant, invertible, 1e-12);
    if (!invertible) {
      result.termination = MatchTermination::kSingular;
      break;
    }
    Eigen::Vector3d step = -inverse * eq.g;
    step.z() = std::clamp(step.z(), -options_.max_rotation_step_rad, options_.max_rotation_step_rad);
    result.T_map_sensor = ApplyStep(result.T_map_sensor, step);
    eq = BuildScanNormalEquations(field, points_sensor, result.T_map_sensor, squared);
    if (prior != nullptr) prior->AddTo(result.T_map_sensor, &eq);
    if (step.norm() <= options_.step_tolerance) result.termination = MatchTermination::kStepTooSmall;
  }
  if (prior != nullptr) prior->RemoveFrom(result.T_map_sensor, &eq);  // the scan's own cost and equations
  result.final_cost = eq.cost;
  result.points_in_map = eq.points_in_map;
  result.covariance = CovarianceFromNormalEquations(eq.H, eq.cost, eq.points_in_map);
  return result;
}

}  // namespace wsdf
