#include "core/slam/slam_back_end.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include <gtest/gtest.h>

#include "core/back_end/pose_graph_2d.h"
#include "core/matching/wsdf_lm_matcher.h"
#include "core/slam/slam_state.h"
#include "core/submaps/submap.h"

namespace wsdf {
namespace {

// Two nodes in one submap. The front-end put the second 1.0 m ahead of the first; the odometry says 1.2 m
// and 5 cm to the left. The second match's covariance says it barely sees x (a corridor along x) and sees y
// well. Returns the optimised position of the second node relative to the first.
void AddTwoNodes(SlamBackEnd* back_end, const std::optional<Eigen::Matrix2d>& covariance,
                 double submap_yaw_rad, bool with_odometry) {
  const auto submap = std::make_shared<Submap>(0, Pose2D(0.0, 0.0, submap_yaw_rad),
                                               std::make_unique<WsdfLmMatcher>(WsdfLmMatcherOptions{}),
                                               OccupancyGridOptions{});
  SlamNode first;
  first.T_local_base = Pose2D();
  if (with_odometry) first.T_odom_base = Pose2D();
  first.submaps = {submap};
  back_end->AddNode(first);
  SlamNode second;
  second.stamp = SensorTimeFromSeconds(1.0);
  second.T_local_base = Pose2D(1.0, 0.0, 0.0);
  if (with_odometry) second.T_odom_base = Pose2D(1.2, 0.05, 0.0);
  second.match_translation_covariance = covariance;
  second.submaps = {submap};
  back_end->AddNode(second);
  back_end->Finish();
}

Eigen::Vector2d OptimisedStep(double max_anisotropy, const std::optional<Eigen::Matrix2d>& covariance,
                              double submap_yaw_rad = 0.0) {
  SlamBackEndOptions options;
  options.intra_submap_max_anisotropy = max_anisotropy;
  SlamBackEnd back_end(options);
  AddTwoNodes(&back_end, covariance, submap_yaw_rad, true);
  const Pose2D step = back_end.NodePose(0).inverse() * back_end.NodePose(1);
  return step.translation();
}

const Eigen::Matrix2d kCorridorAlongX = Eigen::Vector2d(1.0, 1e-4).asDiagonal();

TEST(SlamBackEnd, IsotropicScanToSubmapConstraintsHoldTheFrontEndsStep) {
  const Eigen::Vector2d step = OptimisedStep(1.0, kCorridorAlongX);
  EXPECT_LT(step.x(), 1.02);
  EXPECT_LT(std::abs(step.y()), 0.01);
}

TEST(SlamBackEnd, AnisotropicConstraintsLetOdometryHoldTheDirectionTheMatchDoesNotSee) {
  // σ along x becomes 10 × 0.03 m; the odometry's is 0.05 + 0.1 · 1.2 m: the weighted mean is ~1.15 m.
  const Eigen::Vector2d step = OptimisedStep(10.0, kCorridorAlongX);
  EXPECT_GT(step.x(), 1.1);
  EXPECT_LT(std::abs(step.y()), 0.01);  // y stays the match's
}

TEST(SlamBackEnd, AnisotropyFollowsTheSubmapsRotation) {
  // The submap's frame is turned by 90°: the error is expressed in it, the covariance is in the local frame.
  const Eigen::Vector2d step = OptimisedStep(10.0, kCorridorAlongX, 1.5707963267948966);
  EXPECT_GT(step.x(), 1.1);
  EXPECT_LT(std::abs(step.y()), 0.01);
}

TEST(SlamBackEnd, AnisotropyIsCappedAndNeedsACovariance) {
  // A covariance 10⁴ times longer along x is capped at 2 × σ: the front-end's step mostly holds.
  const Eigen::Vector2d capped = OptimisedStep(2.0, kCorridorAlongX);
  EXPECT_LT(capped.x(), 1.05);
  EXPECT_GT(capped.x(), OptimisedStep(1.0, kCorridorAlongX).x());
  // No covariance (the scan was not matched): isotropic.
  EXPECT_LT(OptimisedStep(10.0, std::nullopt).x(), 1.02);
}

TEST(SlamBackEnd, WithoutOdometryTheConstraintStaysIsotropic) {
  // Nothing could hold the direction the match sees least: a weaker constraint would only lose information.
  for (const bool with_odometry : {false, true}) {
    SlamBackEndOptions options;
    options.intra_submap_max_anisotropy = 10.0;
    SlamBackEnd back_end(options);
    AddTwoNodes(&back_end, kCorridorAlongX, 0.0, with_odometry);
    SlamState state;
    back_end.ExportState(&state);
    const Eigen::Matrix3d isotropic = SqrtInformationFromSigmas(
        options.intra_submap_sigma_m, options.intra_submap_sigma_m, options.intra_submap_sigma_rad);
    const auto it = std::find_if(state.constraints.begin(), state.constraints.end(), [](const auto& c) {
      return c.kind == ConstraintKind::kIntraSubmap && c.to_scan.value == 1;
    });
    ASSERT_NE(it, state.constraints.end());
    const PoseGraphConstraint& second = *it;
    if (with_odometry) {
      EXPECT_FALSE(second.sqrt_information.isApprox(isotropic));
    } else {
      EXPECT_TRUE(second.sqrt_information.isApprox(isotropic));
    }
  }
}

TEST(SlamBackEnd, AnisotropyBelowOneIsRefused) {
  SlamBackEndOptions options;
  options.intra_submap_max_anisotropy = 0.5;
  EXPECT_NE(options.Validate().find("intra_submap_max_anisotropy"), std::string::npos);
}

}  // namespace
}  // namespace wsdf
