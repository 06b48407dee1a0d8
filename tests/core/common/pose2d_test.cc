#include "core/common/pose2d.h"

#include <numbers>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(Pose2D, ComposeThenInverseIsIdentity) {
  const Pose2D a(1.0, -2.0, 0.7), b(-0.3, 0.4, -2.9);
  const Pose2D c = (a * b) * b.inverse();
  EXPECT_NEAR(c.x(), a.x(), 1e-12);
  EXPECT_NEAR(c.y(), a.y(), 1e-12);
  EXPECT_NEAR(c.yaw(), a.yaw(), 1e-12);
  const Pose2D identity = a.inverse() * a;
  EXPECT_NEAR(identity.translation().norm(), 0.0, 1e-12);
  EXPECT_NEAR(identity.yaw(), 0.0, 1e-12);
}

TEST(Pose2D, TransformsPoints) {
  const Pose2D T(1.0, 2.0, std::numbers::pi / 2);
  const Eigen::Vector2d p = T * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

TEST(Pose2D, NormalizesYaw) {
  EXPECT_NEAR(Pose2D(0, 0, 3 * std::numbers::pi).yaw(), std::numbers::pi, 1e-12);
  EXPECT_NEAR(Pose2D(0, 0, -3 * std::numbers::pi).yaw(), std::numbers::pi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(2 * std::numbers::pi + 0.1), 0.1, 1e-12);
}

TEST(Pose2D, InterpolatesTheShortWayRound) {
  const Pose2D a(0, 0, std::numbers::pi - 0.1), b(2, 0, -std::numbers::pi + 0.1);
  const Pose2D mid = Interpolate(a, b, 0.5);
  EXPECT_NEAR(mid.x(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.yaw()), std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace wsdf
