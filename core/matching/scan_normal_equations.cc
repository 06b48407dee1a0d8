#include "core/matching/scan_normal_equations.h"

#include <cmath>

namespace wsdf {

namespace {

// ∂S/∂q with the rotation R(θ) already computed: R'(θ)p = R(θ)·(−p_y, p_x).
Eigen::Matrix<double, 2, 3> PointJacobian(const Eigen::Vector2d& point_sensor,
                                          const Eigen::Matrix2d& rotation) {
  Eigen::Matrix<double, 2, 3> jacobian;
  jacobian.leftCols<2>().setIdentity();
  jacobian.col(2) = rotation * Eigen::Vector2d(-point_sensor.y(), point_sensor.x());
  return jacobian;
}

}  // namespace

Eigen::Matrix<double, 2, 3> PointJacobian(const Eigen::Vector2d& point_sensor, double yaw_rad) {
  return PointJacobian(point_sensor, Pose2D(0.0, 0.0, yaw_rad).rotation());
}

ScanNormalEquations BuildScanNormalEquations(const ScanResidualField& field,
                                             std::span<const Eigen::Vector2d> points_sensor,
                                             const Pose2D& T_map_sensor, const RobustLoss& loss) {
  ScanNormalEquations equations;
  const Eigen::Matrix2d rotation = T_map_sensor.rotation();
  for (const Eigen::Vector2d& p : points_sensor) {
    const Eigen::Vector2d p_map = rotation * p + T_map_sensor.translation();
    double r = 0.0;
    Eigen::Vector2d gradient;
    if (!field.Evaluate(p_map, &r, &gradient)) {
      equations.cost += 0.5 * loss.Cost(field.UnknownResidual());
      continue;
    }
    ++equations.points_in_map;
    const Eigen::RowVector3d J = gradient.transpose() * PointJacobian(p, rotation);
    const double w = loss.Weight(r);
    equations.H.noalias() += w * J.transpose() * J;
    equations.g.noalias() += w * r * J.transpose();
    equations.cost += 0.5 * loss.Cost(r);
  }
  return equations;
}

double ScanCost(const ScanResidualField& field, std::span<const Eigen::Vector2d> points_sensor,
                const Pose2D& T_map_sensor, const RobustLoss& loss) {
  const Eigen::Matrix2d rotation = T_map_sensor.rotation();
  double cost = 0.0;
  for (const Eigen::Vector2d& p : points_sensor) {
    double r = 0.0;
    Eigen::Vector2d gradient;
    if (!field.Evaluate(rotation * p + T_map_sensor.translation(), &r, &gradient))
      r = field.UnknownResidual();
    cost += 0.5 * loss.Cost(r);
  }
  return cost;
}

}  // namespace wsdf
