#pragma once

#include <array>
#include <compare>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/back_end/loop_closure_loss.h"
#include "core/common/pose2d.h"

namespace wsdf {

/// Index of a scan node in a PoseGraph2D (assigned in order of AddScanNode, from 0).
struct ScanNodeId {
  int value = -1;
  friend auto operator<=>(const ScanNodeId&, const ScanNodeId&) = default;
};

/// Index of a submap node in a PoseGraph2D (assigned in order of AddSubmapNode, from 0).
struct SubmapId {
  int value = -1;
  friend auto operator<=>(const SubmapId&, const SubmapId&) = default;
};

/// Where a constraint came from; decides its loss function.
enum class ConstraintKind {
  kOdometry,     ///< Between consecutive scans, from wheel odometry (squared loss).
  kIntraSubmap,  ///< A scan matched into the submap it was inserted into (squared loss).
  kLoopClosure,  ///< A scan matched into an older submap (robust loss: a false closure must not bend the
                 ///< map).
};
std::string_view ToString(ConstraintKind kind);

struct PoseGraphOptions {
  /// Loss on loop-closure residuals (the whitened 3-vector's squared norm s): Huber or Cauchy with this scale
  /// (in units of the whitened residual, i.e. standard deviations).
  LoopClosureLoss loop_closure_loss = LoopClosureLoss::kHuber;
  double loop_closure_loss_scale = 1.0;
  /// Solver budget per Optimize call: the solve stops at whichever comes first.
  int max_num_iterations = 50;
  double max_solver_time_in_seconds = 1.0;
  /// Ceres threads; 1 (default) gives bit-identical results run to run.
  int num_threads = 1;

  std::string Validate() const;
};

/// A relative-pose measurement: the pose of node `to` in the frame of node `from` (T_from_to), with the
/// upper-triangular square root of its information matrix over (x, y, θ) (residual r = √I · e, cost ½|r|²).
struct PoseGraphConstraint {
  ConstraintKind kind = ConstraintKind::kOdometry;
  /// kOdometry: from_scan → to_scan. kIntraSubmap / kLoopClosure: submap → to_scan (from_scan unused).
  ScanNodeId from_scan;
  SubmapId submap;
  ScanNodeId to_scan;
  Pose2D T_from_to;
  Eigen::Matrix3d sqrt_information = Eigen::Matrix3d::Identity();
  /// A disabled constraint stays in the graph but is left out of the optimisation (outlier rejection).
  bool enabled = true;
};

/// The outcome of one optimisation.
struct PoseGraphSummary {
  bool usable = false;  ///< Ceres reports a usable solution (converged or stopped by the budget).
  bool converged = false;
  int iterations = 0;
  double initial_cost = 0.0;  ///< Ceres cost ½Σρ(|r|²) before and after.
  double final_cost = 0.0;
  double solve_time_s = 0.0;  ///< As reported by Ceres (wall time of the solve).
  std::size_t residual_blocks = 0;
  std::string message;  ///< Ceres' termination message.
};

/// Sparse pose adjustment in SE(2) (Konolige et al. 2010, Cartographer's optimisation problem) with Ceres:
/// scan nodes and submap nodes, each an (x, y, θ) in the global frame; constraints between them with their
/// own √information; the yaw lives on a wrapped-angle manifold and residual angles are wrapped to (−π, π].
/// The first submap (or the first scan if there is no submap) is held constant, fixing the gauge. Pure
/// computation: the caller decides when to optimise (from a worker thread of its own if it wants). Not
/// thread-safe.
class PoseGraph2D {
 public:
  explicit PoseGraph2D(const PoseGraphOptions& options);

  /// Adds a node with its initial global pose estimate.
  ScanNodeId AddScanNode(const Pose2D& T_global_scan);
  SubmapId AddSubmapNode(const Pose2D& T_global_submap);
  /// Adds a constraint; its node ids must exist (asserted: a programmer error).
  void AddConstraint(const PoseGraphConstraint& constraint);
  void AddOdometryConstraint(ScanNodeId from, ScanNodeId to, const Pose2D& T_from_to,
                             const Eigen::Matrix3d& sqrt_information);
  /// A scan matched into a submap: kIntraSubmap or kLoopClosure.
  void AddSubmapConstraint(ConstraintKind kind, SubmapId submap, ScanNodeId scan, const Pose2D& T_submap_scan,
                           const Eigen::Matrix3d& sqrt_information);

  /// Runs the optimisation from the current estimates and stores the result as the new estimates.
  PoseGraphSummary Optimize();
  /// |√I · e| of constraint `index` (of constraints()) at the current estimates: its error in standard
  /// deviations.
  double WhitenedResidualNorm(std::size_t index) const;
  /// Enables every loop closure whose whitened residual is at most `max_sigmas` at the current estimates and
  /// disables the others (after an optimisation: the closures the rest of the graph contradicts); a later
  /// call may enable them again. Returns how many are disabled.
  std::size_t GateLoopClosures(double max_sigmas);
  /// Enables every constraint.
  void EnableAllConstraints();

  Pose2D ScanPose(ScanNodeId id) const;
  Pose2D SubmapPose(SubmapId id) const;
  std::size_t num_scans() const { return scans_.size(); }
  std::size_t num_submaps() const { return submaps_.size(); }
  const std::vector<PoseGraphConstraint>& constraints() const { return constraints_; }
  const PoseGraphOptions& options() const { return options_; }

 private:
  using Pose3 = std::array<double, 3>;  // x, y, θ
  PoseGraphOptions options_;
  std::vector<Pose3> scans_;
  std::vector<Pose3> submaps_;
  std::vector<PoseGraphConstraint> constraints_;
};

/// The correction the back-end hands to the front-end: the transform from the front-end's local
/// (odometry-like) frame to the optimised global frame, from one node's pose in both frames: T_global_local =
/// T_global_node · T_local_node⁻¹. A local pose P then maps to T_global_local · P.
inline Pose2D GlobalFromLocal(const Pose2D& T_global_node, const Pose2D& T_local_node) {
  return T_global_node * T_local_node.inverse();
}

/// √information for independent standard deviations of x, y (metres) and θ (radians).
inline Eigen::Matrix3d SqrtInformationFromSigmas(double sigma_x_m, double sigma_y_m, double sigma_yaw_rad) {
  return Eigen::Vector3d(1.0 / sigma_x_m, 1.0 / sigma_y_m, 1.0 / sigma_yaw_rad).asDiagonal();
}

/// √information from a covariance over (x, y, θ) (e.g. ScanMatchResult::covariance): the upper-triangular Lᵀ
/// of Σ⁻¹ = L·Lᵀ, so that |Lᵀ·e|² = eᵀ·Σ⁻¹·e. A covariance that is not positive definite gives a zero matrix
/// (the constraint then carries no information), never NaNs.
inline Eigen::Matrix3d SqrtInformationFromCovariance(const Eigen::Matrix3d& covariance) {
  const Eigen::LLT<Eigen::Matrix3d> covariance_llt(covariance);
  if (covariance_llt.info() != Eigen::Success) return Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d information = covariance_llt.solve(Eigen::Matrix3d::Identity());
  const Eigen::LLT<Eigen::Matrix3d> information_llt(0.5 * (information + information.transpose()));
  if (information_llt.info() != Eigen::Success) return Eigen::Matrix3d::Zero();
  return information_llt.matrixU();
}

}  // namespace wsdf
