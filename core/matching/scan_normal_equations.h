#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/robust_loss.h"
#include "core/matching/scan_residual_field.h"

namespace wsdf {

/// The Gauss–Newton normal equations of the scan-matching cost at one pose q = (x, y, θ) of the sensor in
/// the map: H = Σ wᵢ JᵢᵀJᵢ, g = Σ wᵢ Jᵢᵀ rᵢ with Jᵢ = ∇M(Sᵢ(q))ᵀ · ∂Sᵢ/∂q (paper eqs. 3–5) and IRLS
/// weights wᵢ of the robust loss; cost = ½ Σ ρ(rᵢ).
struct ScanNormalEquations {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double cost = 0.0;
  std::size_t points_in_map = 0;  ///< Points that fell on known map cells.
};

/// ∂S/∂q for a sensor-frame point p at yaw θ: the map point S = R(θ)p + t moves as [I | R'(θ)p].
Eigen::Matrix<double, 2, 3> PointJacobian(const Eigen::Vector2d& point_sensor, double yaw_rad);

/// Builds the normal equations at `T_map_sensor`.
ScanNormalEquations BuildScanNormalEquations(const ScanResidualField& field,
                                             std::span<const Eigen::Vector2d> points_sensor,
                                             const Pose2D& T_map_sensor, const RobustLoss& loss);

/// Only the cost ½ Σ ρ(rᵢ) at `T_map_sensor` (for the LM gain ratio).
double ScanCost(const ScanResidualField& field, std::span<const Eigen::Vector2d> points_sensor,
                const Pose2D& T_map_sensor, const RobustLoss& loss);

/// Applies the step h = (Δx, Δy, Δθ) to q (additively in the map frame, as the Jacobian is taken).
inline Pose2D ApplyStep(const Pose2D& T_map_sensor, const Eigen::Vector3d& step) {
  return Pose2D(T_map_sensor.x() + step.x(), T_map_sensor.y() + step.y(), T_map_sensor.yaw() + step.z());
}

}  // namespace wsdf
