#pragma once

#include <cstddef>
#include <span>
#include <string>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/match_prior.h"
#include "core/matching/robust_loss.h"
#include "core/matching/scan_match_result.h"
#include "core/matching/scan_residual_field.h"

namespace wsdf {

struct LevenbergMarquardtOptions {
  /// Iterations (accepted or rejected steps) per map level.
  int max_iterations = 10;
  /// τ: the initial damping is μ₀ = τ·max(diag(H)).
  double initial_damping_factor = 1e-4;
  /// Stop when ‖g‖∞ falls below this.
  double gradient_tolerance = 1e-10;
  /// Stop when the step ‖h‖ (metres and radians together) falls below this.
  double step_tolerance = 1e-4;
  /// Give up (at a minimum) when μ grows beyond this.
  double max_damping = 1e10;
  /// Fewer points on known cells than this: no match, the initial pose is returned.
  std::size_t min_points_in_map = 20;
  RobustLoss loss;

  std::string Validate() const;
};

/// Nielsen's damping schedule (paper eqs. 7–8): on an accepted step with gain ratio ρ,
/// μ ← μ·max(1/3, 1 − (2ρ − 1)³), ν ← 2; on a rejected step μ ← μ·ν, ν ← 2ν. Value type.
class NielsenDamping {
 public:
  explicit NielsenDamping(double initial_mu) : mu_(initial_mu) {}
  void Accept(double gain_ratio);
  void Reject();
  double mu() const { return mu_; }
  double nu() const { return nu_; }

 private:
  double mu_;
  double nu_ = 2.0;
};

/// Matches a scan to a residual field (paper §3.1.4): minimises ½Σρ(M(Sᵢ(q))²) over q = (x, y, θ) by
/// Levenberg–Marquardt, step h = −(H + μI)⁻¹g, gain ratio ρ = (F(q) − F(q + h)) / (L(0) − L(h)) with the
/// predicted decrease L(0) − L(h) = ½hᵀ(μh − g), and Nielsen's damping update. Stateless apart from its
/// options; thread-compatible.
class LevenbergMarquardtScanMatcher {
 public:
  explicit LevenbergMarquardtScanMatcher(const LevenbergMarquardtOptions& options);

  /// Matches `points_sensor` starting from `initial_T_map_sensor`, with `prior` (if any) added to the cost;
  /// the result's costs and covariance are the scan's alone.
  ScanMatchResult Match(const ScanResidualField& field, std::span<const Eigen::Vector2d> points_sensor,
                        const Pose2D& initial_T_map_sensor, const MatchPrior* prior = nullptr) const;

 private:
  LevenbergMarquardtOptions options_;
};

}  // namespace wsdf
