#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>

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
    const double yaw = T_map_sensor_at.yaw() - T_map_sensor.yaw();
    return Eigen::Vector3d(T_map_sensor_at.x() - T_map_sensor.x(), T_map_sensor_at.y() - T_map_sensor.y(),
                           std::remainder(yaw, 2.0 * std::numbers::pi));
  }
  Eigen::Vector3d Weights(std::size_t points) const {
    const auto n = static_cast<double>(points);
    return Eigen::Vector3d(n * translation_weight, n * translation_weight, n * rotation_weight);
  }
  /// Adds the prior's cost, gradient and Hessian at `T_map_sensor_at` to `eq` (the matchers' steps are
  /// additive in x, y, θ, so ∂Δ/∂step = I); returns the prior's cost.
  double AddTo(const Pose2D& T_map_sensor_at, ScanNormalEquations* eq) const {
    const Eigen::Vector3d w = Weights(eq->points_in_map);
    const Eigen::Vector3d delta = Delta(T_map_sensor_at);
    const double cost = 0.5 * delta.dot(w.cwiseProduct(delta));
    eq->cost += cost;
    eq->g += w.cwiseProduct(delta);
    eq->H.diagonal() += w;
    return cost;
  }
};

}  // namespace wsdf
