#include "core/map/deming_line_fit.h"

#include <cmath>

namespace wsdf {

std::optional<Line2D> FitDemingLine(std::span<const Eigen::Vector2d> points_m, double error_variance_ratio) {
  if (points_m.size() < 2) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points_m) mean += p;
  mean /= static_cast<double>(points_m.size());
  double s_xx = 0.0, s_yy = 0.0, s_xy = 0.0;
  for (const Eigen::Vector2d& p : points_m) {
    const Eigen::Vector2d d = p - mean;
    s_xx += d.x() * d.x();
    s_yy += d.y() * d.y();
    s_xy += d.x() * d.y();
  }
  const double delta = error_variance_ratio;
  const double a = s_yy - delta * s_xx;
  const double root = std::sqrt(a * a + 4.0 * delta * s_xy * s_xy);
  if (root == 0.0 && s_xx == 0.0) return std::nullopt;  // all points coincide
  // Direction (1, β) = (2·s_xy, a + root) up to scale; when a < 0 the equivalent form (root − a, 2·δ·s_xy)
  // avoids cancellation (multiply numerator and denominator by root − a).
  Eigen::Vector2d direction =
      a >= 0.0 ? Eigen::Vector2d(2.0 * s_xy, a + root) : Eigen::Vector2d(root - a, 2.0 * delta * s_xy);
  if (direction.squaredNorm() == 0.0) direction = Eigen::Vector2d::UnitY();  // s_xy = 0 and a ≥ 0: vertical
  Line2D line;
  line.point_m = mean;
  line.direction = direction.normalized();
  double sum_squared = 0.0;
  for (const Eigen::Vector2d& p : points_m) {
    const double d = line.SignedDistance(p);
    sum_squared += d * d;
  }
  line.rms_residual_m = std::sqrt(sum_squared / static_cast<double>(points_m.size()));
  return line;
}

}  // namespace wsdf
