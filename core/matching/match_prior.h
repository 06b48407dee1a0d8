#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/scan_normal_equations.h"

namespace wsdf {

/// A prior on a scan match's pose (the odometry prediction), as Cartographer's scan matcher weighs its
/// translation and rotation deltas: the matcher minimises its scan cost plus ½·Δᵀ·W·Δ with
/// Δ = (x − x_p, y − y_p, wrap(θ − θ_p)) and W = n·diag(w_t, w_t, w_θ), n the points on known map cells, so
/// that the weights are per scan point (a point's cost is ½·d², d its distance residual in metres). Where the
/// geometry constrains the pose (walls in every direction, W ≪ JᵀJ) the prior changes little; along a
/// direction the scan cannot see (a corridor's axis) it holds the prediction instead of letting the match
/// slide to wherever a coarse map level's gradient points.
struct MatchPrior {
  Pose2D T_map_sensor;
  double translation_weight = 0.0;  ///< w_t, per point and m².
  double rotation_weight = 0.0;     ///< w_θ, per point and rad².

  Eigen::Vector3d Delta(const Pose2D& T_map_sensor_at) const {
    return Eigen::Vector3d(T_map_sensor_at.x() - T_map_sensor.x(), T_map_sensor_at.y() - T_map_sensor.y(),
                           NormalizeAngle(T_map_sensor_at.yaw() - T_map_sensor.yaw()));
  }
  Eigen::Vector3d Weights(std::size_t points) const {
    const auto n = static_cast<double>(points);
    return Eigen::Vector3d(n * translation_weight, n * translation_weight, n * rotation_weight);
  }
  /// Adds the prior's cost, gradient and Hessian at `T_map_sensor_at` to `eq` (the matchers' steps are
  /// additive in x, y, θ, so ∂Δ/∂step = I).
  void AddTo(const Pose2D& T_map_sensor_at, ScanNormalEquations* eq) const {
    Apply(T_map_sensor_at, 1.0, eq);
  }
  /// Takes what AddTo() added at the same pose out of `eq` again: the scan's own cost and normal equations,
  /// for the match result.
  void RemoveFrom(const Pose2D& T_map_sensor_at, ScanNormalEquations* eq) const {
    Apply(T_map_sensor_at, -1.0, eq);
  }
  /// AddTo() (sign +1) and RemoveFrom() (sign −1).
  void Apply(const Pose2D& T_map_sensor_at, double sign, ScanNormalEquations* eq) const {
    const Eigen::Vector3d w = Weights(eq->points_in_map);
    const Eigen::Vector3d delta = Delta(T_map_sensor_at);
    eq->cost += sign * 0.5 * delta.dot(w.cwiseProduct(delta));
    eq->g += sign * w.cwiseProduct(delta);
    eq->H.diagonal() += sign * w;
  }
};

}  // namespace wsdf
