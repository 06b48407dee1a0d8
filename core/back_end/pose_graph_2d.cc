#include "core/back_end/pose_graph_2d.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <numbers>
#include <numeric>
#include <utility>

#include <ceres/ceres.h>

namespace wsdf {
namespace {

// Wraps an angle (double or Jet) to [−π, π).
template <typename T>
T WrapAngle(const T& angle) {
  using std::floor;
  const T two_pi(2.0 * std::numbers::pi);
  return angle - two_pi * floor((angle + T(std::numbers::pi)) / two_pi);
}

// (x, y, θ) with the yaw wrapped after every step: the yaw never leaves [−π, π).
struct PoseManifoldFunctor {
  template <typename T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    x_plus_delta[0] = x[0] + delta[0];
    x_plus_delta[1] = x[1] + delta[1];
    x_plus_delta[2] = WrapAngle(x[2] + delta[2]);
    return true;
  }
  template <typename T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    y_minus_x[0] = y[0] - x[0];
    y_minus_x[1] = y[1] - x[1];
    y_minus_x[2] = WrapAngle(y[2] - x[2]);
    return true;
  }
};

// The SPA residual of T_from_to: √I · (T_from⁻¹ · T_to ⊖ T_from_to), the angle wrapped.
class RelativePoseCost {
 public:
  RelativePoseCost(const Pose2D& T_from_to, const Eigen::Matrix3d& sqrt_information)
      : measured_(T_from_to.x(), T_from_to.y(), T_from_to.yaw()), sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* from, const T* to, T* residual) const {
    using std::cos;
    using std::sin;
    const T c = cos(from[2]), s = sin(from[2]);
    const T dx = to[0] - from[0], dy = to[1] - from[1];
    Eigen::Matrix<T, 3, 1> error;
    error(0) = c * dx + s * dy - T(measured_.x());
    error(1) = -s * dx + c * dy - T(measured_.y());
    error(2) = WrapAngle(to[2] - from[2] - T(measured_.z()));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> whitened(residual);
    whitened = sqrt_information_.cast<T>() * error;
    return true;
  }

 private:
  Eigen::Vector3d measured_;
  Eigen::Matrix3d sqrt_information_;
};

Pose2D ToPose(const std::array<double, 3>& pose) { return Pose2D(pose[0], pose[1], pose[2]); }
std::array<double, 3> FromPose(const Pose2D& pose) { return {pose.x(), pose.y(), pose.yaw()}; }

}  // namespace

std::string_view ToString(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::kOdometry:
      return "odometry";
    case ConstraintKind::kIntraSubmap:
      return "intra_submap";
    case ConstraintKind::kLoopClosure:
      return "loop_closure";
  }
  return "unknown";
}

std::string PoseGraphOptions::Validate() const {
  if (!(loop_closure_loss_scale > 0.0)) return "pose_graph.loop_closure_loss_scale must be > 0";
  if (max_num_iterations < 1) return "pose_graph.max_num_iterations must be >= 1";
  if (!(max_solver_time_in_seconds > 0.0)) return "pose_graph.max_solver_time_in_seconds must be > 0";
  if (num_threads < 1) return "pose_graph.num_threads must be >= 1";
  return {};
}

PoseGraph2D::PoseGraph2D(const PoseGraphOptions& options) : options_(options) {
  assert(options.Validate().empty());
}

ScanNodeId PoseGraph2D::AddScanNode(const Pose2D& T_global_scan) {
  scans_.push_back(FromPose(T_global_scan));
  return ScanNodeId{static_cast<int>(scans_.size()) - 1};
}

SubmapId PoseGraph2D::AddSubmapNode(const Pose2D& T_global_submap) {
  submaps_.push_back(FromPose(T_global_submap));
  return SubmapId{static_cast<int>(submaps_.size()) - 1};
}

void PoseGraph2D::AddConstraint(const PoseGraphConstraint& constraint) {
  assert(constraint.to_scan.value >= 0 && static_cast<std::size_t>(constraint.to_scan.value) < scans_.size());
  if (constraint.kind == ConstraintKind::kOdometry) {
    assert(constraint.from_scan.value >= 0 &&
           static_cast<std::size_t>(constraint.from_scan.value) < scans_.size());
  } else {
    assert(constraint.submap.value >= 0 &&
           static_cast<std::size_t>(constraint.submap.value) < submaps_.size());
  }
  constraints_.push_back(constraint);
}

void PoseGraph2D::AddOdometryConstraint(ScanNodeId from, ScanNodeId to, const Pose2D& T_from_to,
                                        const Eigen::Matrix3d& sqrt_information) {
  PoseGraphConstraint constraint;
  constraint.kind = ConstraintKind::kOdometry;
  constraint.from_scan = from;
  constraint.to_scan = to;
  constraint.T_from_to = T_from_to;
  constraint.sqrt_information = sqrt_information;
  AddConstraint(constraint);
}

void PoseGraph2D::AddSubmapConstraint(ConstraintKind kind, SubmapId submap, ScanNodeId scan,
                                      const Pose2D& T_submap_scan, const Eigen::Matrix3d& sqrt_information) {
  assert(kind != ConstraintKind::kOdometry);
  PoseGraphConstraint constraint;
  constraint.kind = kind;
  constraint.submap = submap;
  constraint.to_scan = scan;
  constraint.T_from_to = T_submap_scan;
  constraint.sqrt_information = sqrt_information;
  AddConstraint(constraint);
}

PoseGraphSummary PoseGraph2D::Optimize() {
  PoseGraphSummary summary;
  if (scans_.empty() && submaps_.empty()) return summary;

  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::AutoDiffManifold<PoseManifoldFunctor, 3, 3> manifold;
  std::unique_ptr<ceres::LossFunction> loop_loss;
  const double scale = options_.loop_closure_loss_scale;
  if (options_.loop_closure_loss == LoopClosureLoss::kHuber) {
    loop_loss = std::make_unique<ceres::HuberLoss>(scale);
  } else {
    loop_loss = std::make_unique<ceres::CauchyLoss>(scale);
  }

  // Blocks are added in id order, residuals by the scan they constrain and, per scan, in insertion order: the
  // same graph gives the same problem (Ceres' sums depend on the order), also when a caller adds a scan's
  // loop closures after later scans' constraints (SlamBackEnd's batched searches).
  for (std::array<double, 3>& pose : submaps_) problem.AddParameterBlock(pose.data(), 3, &manifold);
  for (std::array<double, 3>& pose : scans_) problem.AddParameterBlock(pose.data(), 3, &manifold);
  std::vector<std::size_t> order(constraints_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
    return constraints_[a].to_scan.value < constraints_[b].to_scan.value;
  });
  for (const std::size_t index : order) {
    const PoseGraphConstraint& c = constraints_[index];
    if (!c.enabled) continue;
    double* from = c.kind == ConstraintKind::kOdometry
                       ? scans_[static_cast<std::size_t>(c.from_scan.value)].data()
                       : submaps_[static_cast<std::size_t>(c.submap.value)].data();
    double* to = scans_[static_cast<std::size_t>(c.to_scan.value)].data();
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseCost, 3, 3, 3>(
        new RelativePoseCost(c.T_from_to, c.sqrt_information));
    problem.AddResidualBlock(cost, c.kind == ConstraintKind::kLoopClosure ? loop_loss.get() : nullptr, from,
                             to);
  }
  // Gauge: the first submap (or the first scan) stays where it is.
  problem.SetParameterBlockConstant(submaps_.empty() ? scans_.front().data() : submaps_.front().data());

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = options_.max_num_iterations;
  solver_options.max_solver_time_in_seconds = options_.max_solver_time_in_seconds;
  solver_options.num_threads = options_.num_threads;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  const std::vector<std::array<double, 3>> scans_before = scans_, submaps_before = submaps_;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options, &problem, &ceres_summary);
  if (!ceres_summary.IsSolutionUsable()) {
    scans_ = scans_before;  // a failed solve leaves the estimates as they were
    submaps_ = submaps_before;
  }

  summary.usable = ceres_summary.IsSolutionUsable();
  summary.converged = ceres_summary.termination_type == ceres::CONVERGENCE;
  summary.iterations = static_cast<int>(ceres_summary.iterations.size());
  summary.initial_cost = ceres_summary.initial_cost;
  summary.final_cost = ceres_summary.final_cost;
  summary.solve_time_s = ceres_summary.total_time_in_seconds;
  summary.residual_blocks = static_cast<std::size_t>(problem.NumResidualBlocks());
  summary.message = ceres_summary.message;
  return summary;
}

double PoseGraph2D::WhitenedResidualNorm(std::size_t index) const {
  assert(index < constraints_.size());
  const PoseGraphConstraint& c = constraints_[index];
  const Pose3& from = c.kind == ConstraintKind::kOdometry
                          ? scans_[static_cast<std::size_t>(c.from_scan.value)]
                          : submaps_[static_cast<std::size_t>(c.submap.value)];
  const Pose3& to = scans_[static_cast<std::size_t>(c.to_scan.value)];
  Eigen::Vector3d residual;
  RelativePoseCost(c.T_from_to, c.sqrt_information)(from.data(), to.data(), residual.data());
  return residual.norm();
}

std::size_t PoseGraph2D::GateLoopClosures(double max_sigmas) {
  std::size_t disabled = 0;
  for (std::size_t i = 0; i < constraints_.size(); ++i) {
    if (constraints_[i].kind != ConstraintKind::kLoopClosure) continue;
    constraints_[i].enabled = WhitenedResidualNorm(i) <= max_sigmas;
    if (!constraints_[i].enabled) ++disabled;
  }
  return disabled;
}

void PoseGraph2D::EnableAllConstraints() {
  for (PoseGraphConstraint& c : constraints_) c.enabled = true;
}

Pose2D PoseGraph2D::ScanPose(ScanNodeId id) const {
  assert(id.value >= 0 && static_cast<std::size_t>(id.value) < scans_.size());
  return ToPose(scans_[static_cast<std::size_t>(id.value)]);
}

Pose2D PoseGraph2D::SubmapPose(SubmapId id) const {
  assert(id.value >= 0 && static_cast<std::size_t>(id.value) < submaps_.size());
  return ToPose(submaps_[static_cast<std::size_t>(id.value)]);
}

}  // namespace wsdf
