#include "core/matching/levenberg_marquardt_scan_matcher.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/front_end/scan_filter.h"
#include "core/matching/wsdf_lm_matcher.h"
#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

TEST(NielsenDamping, FollowsEquationsSevenAndEight) {
  NielsenDamping d(1.0);
  EXPECT_DOUBLE_EQ(d.nu(), 2.0);
  d.Reject();  // μ ← μ·ν = 2, ν ← 4
  EXPECT_DOUBLE_EQ(d.mu(), 2.0);
  EXPECT_DOUBLE_EQ(d.nu(), 4.0);
  d.Reject();  // μ = 8, ν = 8
  EXPECT_DOUBLE_EQ(d.mu(), 8.0);
  EXPECT_DOUBLE_EQ(d.nu(), 8.0);
  d.Accept(0.75);  // 1 − (2·0.75 − 1)³ = 0.875 ≥ 1/3
  EXPECT_DOUBLE_EQ(d.mu(), 8.0 * 0.875);
  EXPECT_DOUBLE_EQ(d.nu(), 2.0);
  d.Accept(1.0);  // 1 − 1 = 0 → clamped to 1/3
  EXPECT_DOUBLE_EQ(d.mu(), 8.0 * 0.875 / 3.0);
  d.Accept(0.1);  // 1 − (−0.8)³ = 1.512: a poor step raises μ
  EXPECT_DOUBLE_EQ(d.mu(), 8.0 * 0.875 / 3.0 * 1.512);
}

class LmInRoom : public ::testing::Test {
 protected:
  void SetUp() override {
    WsdfLmMatcherOptions options;
    matcher_ = std::make_unique<WsdfLmMatcher>(options);
    const FilteredScan scan = FilterScan(world_.Scan(truth_), ScanFilterOptions{});
    matcher_->Insert(scan.points_sensor, scan.ranges_m, truth_);
    // A second scan from elsewhere, matched from an offset guess.
    query_ = FilterScan(world_.Scan(query_truth_), ScanFilterOptions{});
  }

  ScanMatchResult MatchFrom(const Pose2D& guess) const {
    return matcher_->Match(query_.points_sensor, guess);
  }

  testing::SyntheticWorld world_ = testing::SyntheticWorld::Room();
  Pose2D truth_{0.0, 0.0, 0.0};
  Pose2D query_truth_{0.3, 0.2, 0.05};
  std::unique_ptr<WsdfLmMatcher> matcher_;
  FilteredScan query_;
};

// Measured (GCC 12 Release): every start converges to 1.43 mm in x and y and 8.8e-5 rad in yaw of the truth
// (the map's discretisation); the bounds leave ~2.8x so that a regression shows.
constexpr double kXyTolerance = 0.004;
constexpr double kYawTolerance = 2.5e-4;

TEST_F(LmInRoom, ConvergesFromOffsetAlongX) {
  const ScanMatchResult r = MatchFrom(Pose2D(query_truth_.x() + 0.25, query_truth_.y(), query_truth_.yaw()));
  ASSERT_TRUE(r.usable()) << ToString(r.termination);
  EXPECT_NEAR(r.T_map_sensor.x(), query_truth_.x(), kXyTolerance);
  EXPECT_NEAR(r.T_map_sensor.y(), query_truth_.y(), kXyTolerance);
  EXPECT_NEAR(r.T_map_sensor.yaw(), query_truth_.yaw(), kYawTolerance);
  EXPECT_LT(r.final_cost, r.initial_cost);
}

TEST_F(LmInRoom, ConvergesFromOffsetAlongY) {
  const ScanMatchResult r = MatchFrom(Pose2D(query_truth_.x(), query_truth_.y() - 0.25, query_truth_.yaw()));
  ASSERT_TRUE(r.usable()) << ToString(r.termination);
  EXPECT_NEAR(r.T_map_sensor.x(), query_truth_.x(), kXyTolerance);
  EXPECT_NEAR(r.T_map_sensor.y(), query_truth_.y(), kXyTolerance);
  EXPECT_NEAR(r.T_map_sensor.yaw(), query_truth_.yaw(), kYawTolerance);
}

TEST_F(LmInRoom, ConvergesFromOffsetInRotation) {
  const ScanMatchResult r = MatchFrom(Pose2D(query_truth_.x(), query_truth_.y(), query_truth_.yaw() + 0.12));
  ASSERT_TRUE(r.usable()) << ToString(r.termination);
  EXPECT_NEAR(r.T_map_sensor.x(), query_truth_.x(), kXyTolerance);
  EXPECT_NEAR(r.T_map_sensor.y(), query_truth_.y(), kXyTolerance);
  EXPECT_NEAR(r.T_map_sensor.yaw(), query_truth_.yaw(), kYawTolerance);
}

TEST_F(LmInRoom, ConvergesFromCombinedOffsetAndReportsCovariance) {
  const ScanMatchResult r =
      MatchFrom(Pose2D(query_truth_.x() - 0.15, query_truth_.y() + 0.15, query_truth_.yaw() - 0.08));
  ASSERT_TRUE(r.usable()) << ToString(r.termination);
  EXPECT_NEAR(r.T_map_sensor.x(), query_truth_.x(), kXyTolerance);
  EXPECT_NEAR(r.T_map_sensor.y(), query_truth_.y(), kXyTolerance);
  EXPECT_NEAR(r.T_map_sensor.yaw(), query_truth_.yaw(), kYawTolerance);
  EXPECT_GT(r.iterations, 0);
  EXPECT_TRUE(r.covariance.isApprox(r.covariance.transpose()));
  EXPECT_GT(r.covariance.diagonal().minCoeff(), 0.0);
  EXPECT_LT(r.covariance.diagonal().maxCoeff(), 1e-3);
}

TEST_F(LmInRoom, RobustLossAlsoConverges) {
  WsdfLmMatcherOptions options;
  options.lm.loss = RobustLoss{RobustLoss::Kind::kCauchy, 0.05};
  WsdfLmMatcher matcher(options);
  const FilteredScan scan = FilterScan(world_.Scan(truth_), ScanFilterOptions{});
  matcher.Insert(scan.points_sensor, scan.ranges_m, truth_);
  const ScanMatchResult r = matcher.Match(query_.points_sensor, Pose2D(0.45, 0.1, 0.0));
  ASSERT_TRUE(r.usable());
  // Measured: 0.02 mm in x, 0.63 mm in y.
  EXPECT_NEAR(r.T_map_sensor.x(), query_truth_.x(), 0.002);
  EXPECT_NEAR(r.T_map_sensor.y(), query_truth_.y(), 0.002);
}

// A prior where the walls decide (the room) moves the match by millimetres (measured 1.6 mm for a prior
// 14 cm off), and the result reports the scan's own cost.
TEST_F(LmInRoom, AnOdometryPriorChangesLittleWhereTheWallsDecide) {
  const Pose2D guess(query_truth_.x() + 0.1, query_truth_.y() - 0.1, query_truth_.yaw());
  const MatchPrior prior{guess, 0.01, 0.0};
  const ScanMatchResult free = matcher_->MatchLevels(query_.points_sensor, guess, matcher_->levels() - 1, 0);
  const ScanMatchResult held =
      matcher_->MatchLevels(query_.points_sensor, guess, matcher_->levels() - 1, 0, &prior);
  EXPECT_LT((held.T_map_sensor.translation() - free.T_map_sensor.translation()).norm(), 3e-3);
  EXPECT_LT((held.T_map_sensor.translation() - query_truth_.translation()).norm(), kXyTolerance);
  EXPECT_NEAR(held.final_cost, free.final_cost, 0.05 * free.final_cost + 1e-6);
  EXPECT_NEAR(held.covariance(0, 0), free.covariance(0, 0), 0.2 * free.covariance(0, 0));
}

// A corridor whose ends are out of range: nothing in the scan fixes the position along its axis. The walls
// still decide across it; along it, the match with the prior goes to the prior (the odometry), the match
// without it stays wherever it started. Measured: x 1.029 with the prior, 1.380 without; y 0.147 / 0.150.
TEST(LevenbergMarquardtScanMatcher, AnOdometryPriorHoldsTheCorridorsAxis) {
  testing::SyntheticWorld corridor;
  corridor.AddPolygon({{-40, -1}, {40, -1}, {40, 1}, {-40, 1}});
  WsdfLmMatcher matcher{WsdfLmMatcherOptions{}};
  for (const double x : {-4.0, 0.0, 4.0}) {  // a map along 20 m of the corridor
    const Pose2D T(x, 0.0, 0.0);
    const FilteredScan scan =
        FilterScan(corridor.Scan(T, 360, 2.0 * std::numbers::pi, 6.0), ScanFilterOptions{});
    matcher.Insert(scan.points_sensor, scan.ranges_m, T);
  }
  const Pose2D truth(1.0, 0.15, 0.0);
  const FilteredScan query =
      FilterScan(corridor.Scan(truth, 360, 2.0 * std::numbers::pi, 6.0), ScanFilterOptions{});
  const Pose2D odometry(1.0, 0.0, 0.0);  // right along the axis, 15 cm off across it
  const Pose2D guess(1.4, 0.0, 0.0);     // a start 0.4 m off along the axis
  const MatchPrior prior{odometry, 0.01, 0.0};
  const ScanMatchResult held =
      matcher.MatchLevels(query.points_sensor, guess, matcher.levels() - 1, 0, &prior);
  const ScanMatchResult free = matcher.MatchLevels(query.points_sensor, guess, matcher.levels() - 1, 0);
  std::printf("corridor: with prior x %.4f y %.4f, without x %.4f y %.4f\n", held.T_map_sensor.x(),
              held.T_map_sensor.y(), free.T_map_sensor.x(), free.T_map_sensor.y());
  EXPECT_NEAR(held.T_map_sensor.y(), truth.y(), 0.01);
  EXPECT_NEAR(free.T_map_sensor.y(), truth.y(), 0.01);
  EXPECT_NEAR(held.T_map_sensor.x(), odometry.x(), 0.06);
  EXPECT_GT(std::abs(free.T_map_sensor.x() - odometry.x()), 0.2);
}

TEST(LevenbergMarquardtScanMatcher, EmptyMapIsTooFewPoints) {
  WsdfMap map(WsdfMapOptions{});
  LevenbergMarquardtScanMatcher matcher{LevenbergMarquardtOptions{}};
  const std::vector<Eigen::Vector2d> points = {{1, 0}, {0, 1}};
  const ScanMatchResult r = matcher.Match(map, points, Pose2D(1, 2, 0.3));
  EXPECT_EQ(r.termination, MatchTermination::kTooFewPoints);
  EXPECT_FALSE(r.usable());
  EXPECT_DOUBLE_EQ(r.T_map_sensor.x(), 1.0);
  EXPECT_DOUBLE_EQ(r.T_map_sensor.yaw(), 0.3);
}

}  // namespace
}  // namespace wsdf
