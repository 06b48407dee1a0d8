#include "core/evaluation/ate_metric.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// A curved reference path, one pose every 0.1 s.
std::vector<StampedPose2D> ReferencePath() {
  std::vector<StampedPose2D> path;
  for (int i = 0; i < 100; ++i) {
    const double t = 0.1 * i;
    path.push_back({t, Pose2D(3.0 * std::cos(0.3 * t), 2.0 * std::sin(0.5 * t), 0.4 * t)});
  }
  return path;
}

// The reference seen from another frame: T_est_ref * pose.
std::vector<StampedPose2D> Transformed(const std::vector<StampedPose2D>& path, const Pose2D& T_est_ref) {
  std::vector<StampedPose2D> out;
  for (const StampedPose2D& pose : path) out.push_back({pose.stamp_s, T_est_ref * pose.pose});
  return out;
}

TEST(AteMetricTest, RigidlyMovedTrajectoryHasZeroErrorAfterAlignment) {
  const std::vector<StampedPose2D> reference = ReferencePath();
  const Pose2D T_est_ref(-4.0, 7.5, 2.0);
  const AteResult result = ComputeAte(Transformed(reference, T_est_ref), TrajectoryIndex(reference), {});
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.matched, 100u);
  EXPECT_EQ(result.unmatched, 0u);
  EXPECT_NEAR(result.translation_m.rmse, 0.0, 1e-9);
  EXPECT_NEAR(result.translation_m.max, 0.0, 1e-9);
  EXPECT_NEAR(result.rotation_deg.rmse, 0.0, 1e-9);
  const Pose2D T_ref_est = T_est_ref.inverse();
  EXPECT_NEAR(result.T_reference_estimate.x(), T_ref_est.x(), 1e-9);
  EXPECT_NEAR(result.T_reference_estimate.yaw(), T_ref_est.yaw(), 1e-12);
}

TEST(AteMetricTest, FirstPoseAlignmentAlsoUndoesARigidMotion) {
  const std::vector<StampedPose2D> reference = ReferencePath();
  AteOptions options;
  options.alignment = AteAlignment::kFirstPose;
  const AteResult result =
      ComputeAte(Transformed(reference, Pose2D(1, 2, -1)), TrajectoryIndex(reference), options);
  ASSERT_TRUE(result.ok());
  EXPECT_NEAR(result.translation_m.max, 0.0, 1e-9);
}

TEST(AteMetricTest, NoisyTrajectoryScoresTheNoise) {
  const std::vector<StampedPose2D> reference = ReferencePath();
  std::vector<StampedPose2D> estimate = Transformed(reference, Pose2D(0.5, -0.5, 0.3));
  std::mt19937 rng(42);
  std::normal_distribution<double> noise_m(0.0, 0.05);
  for (StampedPose2D& pose : estimate) {
    pose.pose = Pose2D(pose.pose.x() + noise_m(rng), pose.pose.y() + noise_m(rng), pose.pose.yaw());
  }
  const AteResult result = ComputeAte(estimate, TrajectoryIndex(reference), {});
  ASSERT_TRUE(result.ok());
  // 2D noise of 0.05 m per axis has an RMS norm of 0.05 * sqrt(2) = 0.071 m.
  EXPECT_GT(result.translation_m.rmse, 0.05);
  EXPECT_LT(result.translation_m.rmse, 0.09);
  EXPECT_LT(result.translation_m.median, result.translation_m.max);
  EXPECT_LT(std::abs(NormalizeAngle(result.T_reference_estimate.yaw() + 0.3)), 0.01);
}

TEST(AteMetricTest, ReportsRotationalRmse) {
  const std::vector<StampedPose2D> reference = ReferencePath();
  std::vector<StampedPose2D> estimate = reference;
  for (StampedPose2D& pose : estimate) pose.pose = Pose2D(pose.pose.translation(), pose.pose.yaw() + 0.02);
  const AteResult result = ComputeAte(estimate, TrajectoryIndex(reference), {});
  EXPECT_NEAR(result.translation_m.rmse, 0.0, 1e-9);  // Positions are identical: identity alignment.
  EXPECT_NEAR(result.rotation_deg.rmse, 0.02 * kRadToDeg, 1e-9);
}

TEST(AteMetricTest, CountsUnmatchedEstimatePoses) {
  const std::vector<StampedPose2D> reference = ReferencePath();
  std::vector<StampedPose2D> estimate = reference;
  estimate.push_back({50.0, Pose2D(100, 100, 0)});  // No reference near 50 s.
  estimate.push_back({0.55, Pose2D(100, 100, 0)});  // Between two reference stamps, 0.05 s from each.
  const AteResult result = ComputeAte(estimate, TrajectoryIndex(reference), {});
  EXPECT_EQ(result.matched, 100u);
  EXPECT_EQ(result.unmatched, 2u);
  EXPECT_NEAR(result.translation_m.max, 0.0, 1e-9);
}

TEST(AteMetricTest, NoMatchesIsAnError) {
  const std::vector<StampedPose2D> estimate = {{1000.0, Pose2D()}};
  const AteResult result = ComputeAte(estimate, TrajectoryIndex(ReferencePath()), {});
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.matched, 0u);
  EXPECT_NE(result.error.find("no estimated pose"), std::string::npos);
}

TEST(AteMetricTest, OptionsValidate) {
  EXPECT_EQ(AteOptions{}.Validate(), "");
  AteOptions options;
  options.max_time_difference_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf
