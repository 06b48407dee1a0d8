#include "tools/carmen_drift/odometry_drift.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

// 100 odometry poses 0.1 m apart along x: a straight 9.9 m drive.
std::vector<std::optional<Pose2D>> StraightDrive() {
  std::vector<std::optional<Pose2D>> poses;
  for (int i = 0; i < 100; ++i) poses.push_back(Pose2D(0.1 * i, 0.0, 0.0));
  return poses;
}

TEST(OdometryDrift, ScaleErrorStretchesTheDistance) {
  OdometryDriftOptions options;
  options.scale_error = 0.03;
  std::vector<bool> keep;
  const auto drifted = DriftOdometry(StraightDrive(), options, &keep);
  EXPECT_NEAR(drifted.back()->x(), 1.03 * 9.9, 1e-9);
  EXPECT_NEAR(drifted.back()->y(), 0.0, 1e-9);
}

TEST(OdometryDrift, HeadingBiasTurnsPerMetre) {
  OdometryDriftOptions options;
  options.heading_bias_deg_per_m = 2.0;
  std::vector<bool> keep;
  const auto drifted = DriftOdometry(StraightDrive(), options, &keep);
  EXPECT_NEAR(drifted.back()->yaw() * 180.0 / std::numbers::pi, 2.0 * 9.9, 1e-6);
  EXPECT_GT(drifted.back()->y(), 1.0);  // the path curls left
}

TEST(OdometryDrift, DropsAboutTheRequestedShareAndIsDeterministic) {
  OdometryDriftOptions options;
  options.drop_probability = 0.2;
  options.noise_m_per_m = 0.05;
  std::vector<bool> keep_a, keep_b;
  const auto a = DriftOdometry(StraightDrive(), options, &keep_a);
  const auto b = DriftOdometry(StraightDrive(), options, &keep_b);
  EXPECT_EQ(keep_a, keep_b);
  EXPECT_EQ(a.back()->x(), b.back()->x());
  EXPECT_TRUE(keep_a.front());
  const auto dropped = static_cast<int>(std::count(keep_a.begin(), keep_a.end(), false));
  EXPECT_GT(dropped, 8);
  EXPECT_LT(dropped, 35);
}

TEST(OdometryDrift, ScansWithoutOdometryStayWithout) {
  auto poses = StraightDrive();
  poses[10].reset();
  std::vector<bool> keep;
  const auto drifted = DriftOdometry(poses, OdometryDriftOptions{}, &keep);
  EXPECT_FALSE(drifted[10].has_value());
  EXPECT_NEAR(drifted.back()->x(), 9.9, 1e-9);
}

TEST(OdometryDriftOptions, RejectsNonsense) {
  OdometryDriftOptions options;
  EXPECT_EQ(options.Validate(), "");
  options.drop_probability = 1.0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf
