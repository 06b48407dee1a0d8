#include "core/front_end/odometry_calibrator.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
const Eigen::Matrix2d kSeesEverything = 1e-4 * Eigen::Matrix2d::Identity();
const Eigen::Matrix2d kCorridorAlongX =
    Eigen::Vector2d(1e-2, 1e-4).asDiagonal();  // σ 0.1 m along, 0.01 m across

OdometryCalibrationOptions Enabled() {
  OdometryCalibrationOptions options;
  options.enabled = true;
  return options;
}

// Odometry that reports 3 % too much distance and turns 2°/m of driving too far to the left. The true step
// is 0.5 m ahead with a turn of `yaw_rad`.
Pose2D RawStep(double yaw_rad) {
  const double distance_m = 0.5 * 1.03;
  return Pose2D(distance_m, 0.0, yaw_rad + 2.0 / kDegPerRad * distance_m);
}

TEST(OdometryCalibrator, LearnsTheScaleAndTheHeadingBiasFromMatchesThatSeeTheMotion) {
  OdometryCalibrator calibrator(Enabled());
  for (int i = 0; i < 40; ++i) {  // 20 m of odometry
    const double yaw = 0.05 * std::sin(i);
    calibrator.Observe(RawStep(yaw), Pose2D(0.5, 0.0, yaw), kSeesEverything);
  }
  ASSERT_TRUE(calibrator.applied());
  EXPECT_NEAR(calibrator.scale(), 1.0 / 1.03, 1e-6);
  // The ridge (0.1 m² of evidence for no bias against the 10.6 m² of these steps) shrinks it by ~1 %.
  EXPECT_NEAR(calibrator.heading_bias_rad_per_m() * kDegPerRad, 2.0, 0.05);
  EXPECT_NEAR(calibrator.rotation_scale_error(), 0.0, 0.01);
  EXPECT_EQ(calibrator.steps_used_for_scale(), 40u);
  const Pose2D corrected = calibrator.Correct(RawStep(0.1));
  EXPECT_NEAR(corrected.x(), 0.5, 1e-6);
  EXPECT_NEAR(corrected.y(), 0.0, 1e-9);
  EXPECT_NEAR(corrected.yaw(), 0.1, 0.002);
}

TEST(OdometryCalibrator, CorrectsNothingUntilItHasLearntOverTheMinimumDistance) {
  OdometryCalibrator calibrator(Enabled());
  for (int i = 0; i < 10; ++i) calibrator.Observe(RawStep(0.0), Pose2D(0.5, 0.0, 0.0), kSeesEverything);
  EXPECT_FALSE(calibrator.applied());  // 5.15 m of the 10 m
  const Pose2D raw = RawStep(0.0);
  const Pose2D corrected = calibrator.Correct(raw);
  EXPECT_EQ(corrected.x(), raw.x());
  EXPECT_EQ(corrected.yaw(), raw.yaw());
  EXPECT_EQ(calibrator.scale(), 1.0);
  EXPECT_EQ(calibrator.heading_bias_rad_per_m(), 0.0);
}

TEST(OdometryCalibrator, LearnsNoScaleAlongACorridorsAxis) {
  // Along a corridor the match is held at the odometry: its step says nothing about the odometry's scale.
  OdometryCalibrator calibrator(Enabled());
  for (int i = 0; i < 40; ++i) calibrator.Observe(RawStep(0.0), Pose2D(0.515, 0.0, 0.0), kCorridorAlongX);
  ASSERT_TRUE(calibrator.applied());  // the heading is learnt
  EXPECT_NEAR(calibrator.heading_bias_rad_per_m() * kDegPerRad, 2.0, 0.05);
  EXPECT_EQ(calibrator.steps_used_for_scale(), 0u);
  EXPECT_EQ(calibrator.scale(), 1.0);
  // Across the corridor the same match sees the motion: a step sideways teaches the scale.
  OdometryCalibrator sideways(Enabled());
  for (int i = 0; i < 40; ++i)
    sideways.Observe(Pose2D(0.0, 0.515, 0.0), Pose2D(0.0, 0.5, 0.0), kCorridorAlongX);
  EXPECT_NEAR(sideways.scale(), 1.0 / 1.03, 1e-6);
}

TEST(OdometryCalibrator, LeavesOutStepsTheMatchContradicts) {
  OdometryCalibrator calibrator(Enabled());
  for (int i = 0; i < 40; ++i) {
    calibrator.Observe(RawStep(0.0), Pose2D(0.5, 0.0, 0.0), kSeesEverything);
    calibrator.Observe(RawStep(0.0), Pose2D(0.0, 0.0, 0.0), kSeesEverything);  // a stale odometry / a slip
    calibrator.Observe(RawStep(0.0), Pose2D(0.5, 0.0, 0.5), kSeesEverything);  // 29° off: a wrong match
    calibrator.Observe(Pose2D(0.05, 0.0, 0.0), Pose2D(0.5, 0.0, 0.0), kSeesEverything);  // too short
  }
  EXPECT_EQ(calibrator.steps_used_for_heading(), 40u);
  EXPECT_NEAR(calibrator.scale(), 1.0 / 1.03, 1e-6);
  EXPECT_NEAR(calibrator.heading_bias_rad_per_m() * kDegPerRad, 2.0, 0.05);
}

TEST(OdometryCalibrator, TellsARotationScaleErrorFromAHeadingBias) {
  // Odometry that reports 90 % of every turn and has no bias: straight steps and turns on the spot.
  OdometryCalibrator calibrator(Enabled());
  for (int i = 0; i < 40; ++i) {
    calibrator.Observe(Pose2D(0.5, 0.0, 0.0), Pose2D(0.5, 0.0, 0.0), kSeesEverything);
    const double turn_rad = i % 2 == 0 ? 0.3 : -0.2;
    calibrator.Observe(Pose2D(0.15, 0.0, 0.9 * turn_rad), Pose2D(0.15, 0.0, turn_rad), kSeesEverything);
  }
  ASSERT_TRUE(calibrator.applied());
  EXPECT_NEAR(calibrator.heading_bias_rad_per_m() * kDegPerRad, 0.0, 0.1);
  EXPECT_NEAR(calibrator.rotation_scale_error(), 1.0 - 1.0 / 0.9, 0.01);  // c: θ_true = (1 − c)·θ_odom
  EXPECT_NEAR(calibrator.Correct(Pose2D(0.0, 0.0, 0.9)).yaw(), 1.0, 0.01);
}

TEST(OdometryCalibrator, ClampsTheEstimate) {
  OdometryCalibrationOptions options = Enabled();
  options.max_scale_correction = 0.01;
  options.max_heading_bias_rad_per_m = 1.0 / kDegPerRad;
  OdometryCalibrator calibrator(options);
  for (int i = 0; i < 40; ++i) calibrator.Observe(RawStep(0.0), Pose2D(0.5, 0.0, 0.0), kSeesEverything);
  EXPECT_DOUBLE_EQ(calibrator.scale(), 0.99);
  EXPECT_NEAR(calibrator.heading_bias_rad_per_m() * kDegPerRad, 1.0, 1e-9);
}

TEST(OdometryCalibrator, DisabledItLearnsAndCorrectsNothing) {
  OdometryCalibrator calibrator(OdometryCalibrationOptions{});
  for (int i = 0; i < 40; ++i) calibrator.Observe(RawStep(0.0), Pose2D(0.5, 0.0, 0.0), kSeesEverything);
  EXPECT_FALSE(calibrator.applied());
  EXPECT_EQ(calibrator.steps_used_for_heading(), 0u);
  EXPECT_EQ(calibrator.Correct(RawStep(0.0)).x(), RawStep(0.0).x());
}

TEST(OdometryCalibrationOptions, RejectsBadValues) {
  OdometryCalibrationOptions options;
  EXPECT_EQ(options.Validate(), "");
  options.min_step_m = 0.0;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.max_along_track_sigma_ratio = 0.5;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.max_scale_correction = 1.0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf
