#include "core/matching/levenberg_marquardt_scan_matcher.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>

#include "core/matching/scan_normal_equations.h"

namespace wsdf {

std::string LevenbergMarquardtOptions::Validate() const {
  if (max_iterations < 1) return "lm.max_iterations must be >= 1";
  if (!(initial_damping_factor > 0.0)) return "lm.initial_damping_factor must be > 0";
  if (!(gradient_tolerance >= 0.0) || !(step_tolerance >= 0.0)) return "lm tolerances must be >= 0";
  if (!(max_damping > 0.0)) return "lm.max_damping must be > 0";
  if (!(loss.scale > 0.0)) return "lm.loss.scale must be > 0";
  return {};
}

void NielsenDamping::Accept(double gain_ratio) {
  const double t = 2.0 * gain_ratio - 1.0;
  mu_ *= std::max(1.0 / 3.0, 1.0 - t * t * t);
  nu_ = 2.0;
}

void NielsenDamping::Reject() {
  mu_ *= nu_;
  nu_ *= 2.0;
}

LevenbergMarquardtScanMatcher::LevenbergMarquardtScanMatcher(const LevenbergMarquardtOptions& options)
    : options_(options) {
  assert(options.Validate().empty());
}

ScanMatchResult LevenbergMarquardtScanMatcher::Match(const ScanResidualField& field,
                                                     std::span<const Eigen::Vector2d> points_sensor,
                                                     const Pose2D& initial_T_map_sensor,
                                                     const MatchPrior* prior) const {
  ScanMatchResult result;
  result.T_map_sensor = initial_T_map_sensor;
  ScanNormalEquations eq =
      BuildScanNormalEquations(field, points_sensor, initial_T_map_sensor, options_.loss);
  result.initial_cost = result.final_cost = eq.cost;
  if (prior != nullptr) prior->AddTo(initial_T_map_sensor, &eq);
  result.points_in_map = eq.points_in_map;
  if (eq.points_in_map < options_.min_points_in_map) {
    result.termination = MatchTermination::kTooFewPoints;
    return result;
  }
  NielsenDamping damping(options_.initial_damping_factor * eq.H.diagonal().maxCoeff());
  result.termination = MatchTermination::kMaxIterations;
  for (result.iterations = 0; result.iterations < options_.max_iterations; ++result.iterations) {
    if (eq.g.lpNorm<Eigen::Infinity>() <= options_.gradient_tolerance) {
      result.termination = MatchTermination::kGradientTooSmall;
      break;
    }
    const Eigen::Vector3d step = (eq.H + damping.mu() * Eigen::Matrix3d::Identity()).ldlt().solve(-eq.g);
    if (step.norm() <= options_.step_tolerance) {
      result.termination = MatchTermination::kStepTooSmall;
      break;
    }
    const Pose2D candidate = ApplyStep(result.T_map_sensor, step);
    // The normal equations at the candidate carry its cost; one pass over the points serves both the gain
    // ratio and, if the step is accepted, the next iteration.
    ScanNormalEquations candidate_eq =
        BuildScanNormalEquations(field, points_sensor, candidate, options_.loss);
    if (prior != nullptr) prior->AddTo(candidate, &candidate_eq);
    const double predicted_decrease = 0.5 * step.dot(damping.mu() * step - eq.g);
    const double gain_ratio = (eq.cost - candidate_eq.cost) / predicted_decrease;
    if (predicted_decrease > 0.0 && gain_ratio > 0.0) {
      result.T_map_sensor = candidate;
      eq = std::move(candidate_eq);
      damping.Accept(gain_ratio);
    } else {
      damping.Reject();
      if (damping.mu() > options_.max_damping) {
        result.termination = MatchTermination::kDampingOverflow;
        break;
      }
    }
  }
  if (prior != nullptr) prior->RemoveFrom(result.T_map_sensor, &eq);  // the scan's own cost and equations
  result.final_cost = eq.cost;
  result.points_in_map = eq.points_in_map;
  result.covariance = CovarianceFromNormalEquations(eq.H, eq.cost, eq.points_in_map);
  return result;
}

}  // namespace wsdf
