#include "core/matching/scan_match_result.h"

#include <Eigen/LU>

namespace wsdf {

std::string_view ToString(MatchTermination termination) {
  switch (termination) {
    case MatchTermination::kStepTooSmall:
      return "step_too_small";
    case MatchTermination::kGradientTooSmall:
      return "gradient_too_small";
    case MatchTermination::kMaxIterations:
      return "max_iterations";
    case MatchTermination::kTooFewPoints:
      return "too_few_points";
    case MatchTermination::kDampingOverflow:
      return "damping_overflow";
    case MatchTermination::kSingular:
      return "singular";
  }
  return "unknown";
}

Eigen::Matrix3d CovarianceFromNormalEquations(const Eigen::Matrix3d& H, double cost, std::size_t points) {
  constexpr double kUnobservableVariance = 1e6;
  const double sigma2 = points > 3 ? 2.0 * cost / static_cast<double>(points - 3) : 1.0;
  Eigen::Matrix3d inverse;
  bool invertible = false;
  double determinant = 0.0;
  H.computeInverseAndDetWithCheck(inverse, determinant, invertible, 1e-12);
  if (!invertible) return Eigen::Matrix3d::Identity() * kUnobservableVariance;
  return sigma2 * inverse;
}

}  // namespace wsdf
