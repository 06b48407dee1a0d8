#pragma once

#include <Eigen/Core>

namespace wsdf {

/// A map as the scan matcher sees it: a residual r(p) for a scan point at map position p, and its
/// gradient dr/dp. The matchers minimise Σ ρ(r(T·p_i)²) over the pose T. Implementations are read-only
/// during matching and may be called from one thread at a time.
class ScanResidualField {
 public:
  virtual ~ScanResidualField() = default;

  /// Residual and gradient at `point_map`; false where the map knows nothing there (the point then
  /// counts with UnknownResidual() and no gradient, so that costs stay comparable between poses).
  virtual bool Evaluate(const Eigen::Vector2d& point_map, double* residual,
                        Eigen::Vector2d* gradient) const = 0;

  /// The residual charged for a point that falls where the map knows nothing.
  virtual double UnknownResidual() const = 0;
};

}  // namespace wsdf
