#pragma once

#include <optional>
#include <span>

#include <Eigen/Core>

namespace wsdf {

/// A line through `point_m` with unit `direction`; `normal` is `direction` turned +90°.
struct Line2D {
  Eigen::Vector2d point_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  /// Root-mean-square orthogonal distance of the fitted points to the line, metres.
  double rms_residual_m = 0.0;

  Eigen::Vector2d normal() const { return Eigen::Vector2d(-direction.y(), direction.x()); }
  /// Signed orthogonal distance of `p_m` to the line, positive on the side `normal()` points to.
  double SignedDistance(const Eigen::Vector2d& p_m) const { return normal().dot(p_m - point_m); }
};

/// Deming regression (errors in both coordinates) of a line through 2D points (paper §3.1.2).
/// `error_variance_ratio` is δ = var(error in y) / var(error in x); δ = 1 (the default, and the only
/// value that does not depend on the map's axes) is orthogonal regression. The slope is
///   β = (s_yy − δ·s_xx + √((s_yy − δ·s_xx)² + 4·δ·s_xy²)) / (2·s_xy),
/// which is evaluated in its stable form so that vertical lines (β → ∞) come out as well.
/// Returns nullopt for fewer than two points or when all points coincide.
std::optional<Line2D> FitDemingLine(std::span<const Eigen::Vector2d> points_m,
                                    double error_variance_ratio = 1.0);

}  // namespace wsdf
