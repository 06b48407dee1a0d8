#include "core/back_end/pose_graph_2d.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>

namespace wsdf {
namespace {

constexpr int kScans = 80;
constexpr int kScansPerSubmap = 10;

// A robot drives once round a circle of radius 4 m (the yaw crosses ±π) and builds a submap every 10 scans;
// each scan is matched into its submap and into the previous one while they overlap (accurate, 2 cm / 0.6°),
// odometry drifts (scale +3 %, heading bias 3°/m, weaker weights), and the last scans close the loop into
// the first submap. Initial estimates are the integrated odometry, as a front-end without loop closure has.
struct LoopScenario {
  std::vector<Pose2D> truth_scans;
  std::vector<Pose2D> truth_submaps;
  std::vector<Pose2D> odometry_scans;

  explicit LoopScenario(unsigned seed) {
    const double step_m = 2.0 * std::numbers::pi * 4.0 / kScans, step_rad = 2.0 * std::numbers::pi / kScans;
    Pose2D truth, odometry;
    for (int i = 0; i < kScans; ++i) {
      truth_scans.push_back(truth);
      odometry_scans.push_back(odometry);
      if (i % kScansPerSubmap == 0) truth_submaps.push_back(truth);
      truth = truth * Pose2D(step_m, 0.0, step_rad);
      odometry = odometry * Pose2D(1.03 * step_m, 0.0, step_rad + 0.052 * step_m);
    }
    rng.seed(seed);
  }

  Pose2D Noisy(const Pose2D& pose, double sigma_m, double sigma_rad) {
    std::normal_distribution<double> n(0.0, 1.0);
    return Pose2D(pose.x() + sigma_m * n(rng), pose.y() + sigma_m * n(rng), pose.yaw() + sigma_rad * n(rng));
  }

  // The graph, optionally with one false loop closure: scan 40 (across the circle) claimed to sit where
  // scan 79 is, in submap 0.
  PoseGraph2D Build(const PoseGraphOptions& options, bool false_closure,
                    ConstraintKind false_closure_kind = ConstraintKind::kLoopClosure) {
    PoseGraph2D graph(options);
    for (int k = 0; k < kScans / kScansPerSubmap; ++k)
      graph.AddSubmapNode(odometry_scans[static_cast<std::size_t>(k * kScansPerSubmap)]);
    for (const Pose2D& pose : odometry_scans) graph.AddScanNode(pose);
    const Eigen::Matrix3d match_information = SqrtInformationFromSigmas(0.02, 0.02, 0.01);
    const Eigen::Matrix3d odometry_information = SqrtInformationFromSigmas(0.1, 0.1, 0.05);
    for (int j = 0; j < kScans; ++j) {
      const ScanNodeId scan{j};
      const int k = j / kScansPerSubmap;
      for (int submap = std::max(0, j % kScansPerSubmap < 5 ? k - 1 : k); submap <= k; ++submap) {
        graph.AddSubmapConstraint(
            ConstraintKind::kIntraSubmap, SubmapId{submap}, scan,
            Noisy(Relative(truth_submaps[static_cast<std::size_t>(submap)], Scan(j)), 0.02, 0.01),
            match_information);
      }
      if (j > 0) {
        graph.AddOdometryConstraint(ScanNodeId{j - 1}, scan, Relative(Odometry(j - 1), Odometry(j)),
                                    odometry_information);
      }
    }
    for (int j = 76; j < kScans; ++j) {
      graph.AddSubmapConstraint(ConstraintKind::kLoopClosure, SubmapId{0}, ScanNodeId{j},
                                Noisy(Relative(truth_submaps[0], Scan(j)), 0.02, 0.01), match_information);
    }
    if (false_closure) {
      graph.AddSubmapConstraint(false_closure_kind, SubmapId{0}, ScanNodeId{40},
                                Relative(truth_submaps[0], Scan(79)), match_information);
    }
    return graph;
  }

  double MaxError(const PoseGraph2D& graph) const {
    double worst = 0.0;
    for (int j = 0; j < kScans; ++j)
      worst = std::max(worst, (graph.ScanPose(ScanNodeId{j}).translation() - Scan(j).translation()).norm());
    return worst;
  }

  static Pose2D Relative(const Pose2D& a, const Pose2D& b) { return a.inverse() * b; }
  const Pose2D& Scan(int j) const { return truth_scans[static_cast<std::size_t>(j)]; }
  const Pose2D& Odometry(int j) const { return odometry_scans[static_cast<std::size_t>(j)]; }

  std::mt19937 rng;
};

TEST(PoseGraphOptions, Validate) {
  EXPECT_EQ(PoseGraphOptions{}.Validate(), "");
  PoseGraphOptions options;
  options.loop_closure_loss_scale = 0.0;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.max_solver_time_in_seconds = -1.0;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.num_threads = 0;
  EXPECT_NE(options.Validate(), "");
}

TEST(PoseGraph2D, RecoversTruePosesFromDriftingOdometry) {
  LoopScenario scenario(1);
  PoseGraph2D graph = scenario.Build(PoseGraphOptions{}, false);
  const double before = scenario.MaxError(graph);
  const PoseGraphSummary summary = graph.Optimize();
  const double after = scenario.MaxError(graph);
  RecordProperty("error_before_m", std::to_string(before));
  RecordProperty("error_after_m", std::to_string(after));
  EXPECT_TRUE(summary.usable) << summary.message;
  EXPECT_GT(summary.iterations, 1);
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  EXPECT_EQ(summary.residual_blocks, graph.constraints().size());
  EXPECT_GT(before, 1.0);
  EXPECT_LT(after, 0.12) << "before " << before;
  // The submaps moved to their true poses too.
  for (std::size_t k = 1; k < graph.num_submaps(); ++k) {
    const Pose2D submap = graph.SubmapPose(SubmapId{static_cast<int>(k)});
    EXPECT_LT((submap.translation() - scenario.truth_submaps[k].translation()).norm(), 0.1);
    EXPECT_LT(std::abs(NormalizeAngle(submap.yaw() - scenario.truth_submaps[k].yaw())), 0.03);
  }
}

// One false loop closure with the robust loss barely moves the map; with a squared loss it bends it.
TEST(PoseGraph2D, FalseLoopClosureDoesNotBendTheGraph) {
  LoopScenario clean_scenario(2), false_scenario(2), squared_scenario(2);
  PoseGraph2D clean = clean_scenario.Build(PoseGraphOptions{}, false);
  PoseGraph2D with_false = false_scenario.Build(PoseGraphOptions{}, true);
  PoseGraph2D squared = squared_scenario.Build(PoseGraphOptions{}, true, ConstraintKind::kIntraSubmap);
  ASSERT_TRUE(clean.Optimize().usable);
  ASSERT_TRUE(with_false.Optimize().usable);
  ASSERT_TRUE(squared.Optimize().usable);
  const double clean_error = clean_scenario.MaxError(clean);
  const double false_error = false_scenario.MaxError(with_false);
  const double squared_error = squared_scenario.MaxError(squared);
  RecordProperty("clean_error_m", std::to_string(clean_error));
  RecordProperty("false_closure_error_m", std::to_string(false_error));
  RecordProperty("false_closure_squared_loss_error_m", std::to_string(squared_error));
  EXPECT_LT(clean_error, 0.1);
  EXPECT_LT(false_error, clean_error + 0.05);
  EXPECT_GT(squared_error, 1.0);
}

TEST(PoseGraph2D, CauchyLossAlsoRejectsTheFalseClosure) {
  PoseGraphOptions options;
  options.loop_closure_loss = LoopClosureLoss::kCauchy;
  LoopScenario scenario(3);
  PoseGraph2D graph = scenario.Build(options, true);
  ASSERT_TRUE(graph.Optimize().usable);
  EXPECT_LT(scenario.MaxError(graph), 0.15);
}

// The gate of SlamBackEnd's two-pass optimisation: after a solve with the false closure, it is the one loop
// closure far off (its residual is in standard deviations of the closure's 2 cm / 0.6°), the true ones fit.
// Disabled, it is left out of the next solve, which then lands where the clean graph does.
TEST(PoseGraph2D, GateDisablesTheContradictedClosureAndTheNextSolveIgnoresIt) {
  LoopScenario clean_scenario(4), false_scenario(4);
  PoseGraph2D clean = clean_scenario.Build(PoseGraphOptions{}, false);
  PoseGraph2D graph = false_scenario.Build(PoseGraphOptions{}, true);
  ASSERT_TRUE(clean.Optimize().usable);
  ASSERT_TRUE(graph.Optimize().usable);
  const std::size_t false_index = graph.constraints().size() - 1;  // Build() adds it last
  ASSERT_EQ(graph.constraints()[false_index].kind, ConstraintKind::kLoopClosure);
  EXPECT_GT(graph.WhitenedResidualNorm(false_index), 100.0);
  EXPECT_EQ(graph.GateLoopClosures(20.0), 1u);
  EXPECT_FALSE(graph.constraints()[false_index].enabled);
  for (std::size_t i = 0; i < false_index; ++i) EXPECT_TRUE(graph.constraints()[i].enabled) << i;
  const PoseGraphSummary summary = graph.Optimize();
  ASSERT_TRUE(summary.usable);
  EXPECT_EQ(summary.residual_blocks, graph.constraints().size() - 1);
  EXPECT_LT(std::abs(false_scenario.MaxError(graph) - clean_scenario.MaxError(clean)), 0.005);
  // Judged afresh: a gate wide enough enables it again; EnableAllConstraints() too.
  EXPECT_EQ(graph.GateLoopClosures(1e6), 0u);
  EXPECT_TRUE(graph.constraints()[false_index].enabled);
  graph.GateLoopClosures(20.0);
  graph.EnableAllConstraints();
  EXPECT_TRUE(graph.constraints()[false_index].enabled);
}

TEST(PoseGraph2D, WhitenedResidualIsTheErrorInStandardDeviations) {
  PoseGraph2D graph(PoseGraphOptions{});
  const ScanNodeId a = graph.AddScanNode(Pose2D());
  const ScanNodeId b = graph.AddScanNode(Pose2D(1.0, 0.0, 0.0));
  // Measured 1.3 m ahead with σ 0.1 m: 0.3 m off = 3σ.
  graph.AddOdometryConstraint(a, b, Pose2D(1.3, 0.0, 0.0), SqrtInformationFromSigmas(0.1, 0.1, 0.1));
  EXPECT_NEAR(graph.WhitenedResidualNorm(0), 3.0, 1e-9);
}

TEST(PoseGraph2D, FirstSubmapHoldsTheGauge) {
  LoopScenario scenario(4);
  PoseGraph2D graph = scenario.Build(PoseGraphOptions{}, false);
  const Pose2D before = graph.SubmapPose(SubmapId{0});
  ASSERT_TRUE(graph.Optimize().usable);
  const Pose2D after = graph.SubmapPose(SubmapId{0});
  EXPECT_EQ(after.x(), before.x());
  EXPECT_EQ(after.y(), before.y());
  EXPECT_EQ(after.yaw(), before.yaw());
}

TEST(PoseGraph2D, WithoutSubmapsTheFirstScanHoldsTheGauge) {
  PoseGraph2D graph(PoseGraphOptions{});
  const ScanNodeId a = graph.AddScanNode(Pose2D(1.0, 2.0, 0.5));
  const ScanNodeId b = graph.AddScanNode(Pose2D(0.0, 0.0, 0.0));
  graph.AddOdometryConstraint(a, b, Pose2D(1.0, 0.0, 0.0), Eigen::Matrix3d::Identity());
  ASSERT_TRUE(graph.Optimize().usable);
  EXPECT_EQ(graph.ScanPose(a).x(), 1.0);
  EXPECT_NEAR(graph.ScanPose(b).x(), 1.0 + std::cos(0.5), 1e-6);
  EXPECT_NEAR(graph.ScanPose(b).y(), 2.0 + std::sin(0.5), 1e-6);
}

// A chain across ±π: the residual angles and the yaw manifold wrap, so 3.1 → 3.1 + 0.1 lands on −π + 0.058
// and the cost goes to zero instead of the solver trying to undo a 2π jump.
TEST(PoseGraph2D, AnglesWrapAcrossPi) {
  PoseGraph2D graph(PoseGraphOptions{});
  const ScanNodeId a = graph.AddScanNode(Pose2D(0.0, 0.0, 3.1));
  const ScanNodeId b = graph.AddScanNode(Pose2D(-1.0, 0.1, -3.1));  // initial yaw already across the seam
  const ScanNodeId c = graph.AddScanNode(Pose2D(-2.0, 0.0, 3.0));   // and this one on the other side
  graph.AddOdometryConstraint(a, b, Pose2D(1.0, 0.0, 0.1), Eigen::Matrix3d::Identity());
  graph.AddOdometryConstraint(b, c, Pose2D(1.0, 0.0, 0.1), Eigen::Matrix3d::Identity());
  const PoseGraphSummary summary = graph.Optimize();
  ASSERT_TRUE(summary.usable);
  EXPECT_LT(summary.final_cost, 1e-12);
  const Pose2D expected_b = Pose2D(0.0, 0.0, 3.1) * Pose2D(1.0, 0.0, 0.1);
  const Pose2D expected_c = expected_b * Pose2D(1.0, 0.0, 0.1);
  EXPECT_NEAR(NormalizeAngle(graph.ScanPose(b).yaw() - expected_b.yaw()), 0.0, 1e-6);
  EXPECT_NEAR(NormalizeAngle(graph.ScanPose(c).yaw() - expected_c.yaw()), 0.0, 1e-6);
  EXPECT_NEAR((graph.ScanPose(c).translation() - expected_c.translation()).norm(), 0.0, 1e-6);
  // Returned yaws are normalised.
  EXPECT_LE(std::abs(graph.ScanPose(c).yaw()), std::numbers::pi);
}

TEST(PoseGraph2D, TwoSolvesGiveIdenticalBits) {
  LoopScenario first_scenario(5), second_scenario(5);
  PoseGraph2D first = first_scenario.Build(PoseGraphOptions{}, true);
  PoseGraph2D second = second_scenario.Build(PoseGraphOptions{}, true);
  const PoseGraphSummary a = first.Optimize(), b = second.Optimize();
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(std::memcmp(&a.final_cost, &b.final_cost, sizeof(double)), 0);
  for (int j = 0; j < kScans; ++j) {
    const Pose2D p = first.ScanPose(ScanNodeId{j}), q = second.ScanPose(ScanNodeId{j});
    const double pv[3] = {p.x(), p.y(), p.yaw()}, qv[3] = {q.x(), q.y(), q.yaw()};
    ASSERT_EQ(std::memcmp(pv, qv, sizeof(pv)), 0) << "scan " << j;
  }
}

TEST(PoseGraph2D, EmptyGraphIsNotUsable) {
  PoseGraph2D graph(PoseGraphOptions{});
  EXPECT_FALSE(graph.Optimize().usable);
}

TEST(PoseGraph2D, GlobalFromLocalMapsTheLocalPoseOntoTheGlobalOne) {
  const Pose2D T_global_node(3.0, -1.0, 2.0), T_local_node(0.5, 0.2, -0.4);
  const Pose2D T_global_local = GlobalFromLocal(T_global_node, T_local_node);
  const Pose2D mapped = T_global_local * T_local_node;
  EXPECT_NEAR(mapped.x(), T_global_node.x(), 1e-12);
  EXPECT_NEAR(mapped.y(), T_global_node.y(), 1e-12);
  EXPECT_NEAR(NormalizeAngle(mapped.yaw() - T_global_node.yaw()), 0.0, 1e-12);
}

TEST(PoseGraph2D, SqrtInformationFromCovarianceWhitensTheError) {
  Eigen::Matrix3d covariance;
  covariance << 0.04, 0.01, 0.0, 0.01, 0.09, 0.002, 0.0, 0.002, 0.01;
  const Eigen::Matrix3d sqrt_information = SqrtInformationFromCovariance(covariance);
  EXPECT_TRUE((sqrt_information.transpose() * sqrt_information).isApprox(covariance.inverse(), 1e-9));
  EXPECT_EQ(sqrt_information(1, 0), 0.0);  // upper triangular
  const Eigen::Vector3d e(0.1, -0.2, 0.05);
  EXPECT_NEAR((sqrt_information * e).squaredNorm(), e.dot(covariance.inverse() * e), 1e-9);
  EXPECT_TRUE(SqrtInformationFromCovariance(Eigen::Matrix3d::Zero()).isZero());
  EXPECT_TRUE(SqrtInformationFromCovariance(-Eigen::Matrix3d::Identity()).isZero());
  EXPECT_TRUE(SqrtInformationFromSigmas(0.5, 0.25, 0.1)
                  .isApprox(Eigen::Vector3d(2.0, 4.0, 10.0).asDiagonal().toDenseMatrix()));
}

TEST(PoseGraph2D, ConstraintKindNames) {
  EXPECT_EQ(ToString(ConstraintKind::kOdometry), "odometry");
  EXPECT_EQ(ToString(ConstraintKind::kIntraSubmap), "intra_submap");
  EXPECT_EQ(ToString(ConstraintKind::kLoopClosure), "loop_closure");
}

}  // namespace
}  // namespace wsdf
