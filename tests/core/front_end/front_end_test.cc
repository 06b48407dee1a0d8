#include "core/front_end/front_end.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

// Drives a robot along an arc through the synthetic room; odometry under-reports rotation by 15 % and
// translation by 5 % (as the CSAIL log's odometry does), and the front-end must stay close to the truth.
class FrontEndDrive : public ::testing::TestWithParam<FrontEndKind> {
 protected:
  double FinalError(FrontEndOptions options, bool feed_odometry) {
    const auto world = testing::SyntheticWorld::Room();
    FrontEnd front_end(options);
    std::mt19937 rng(3);
    std::normal_distribution<float> range_noise(0.0f, 0.01f);
    Pose2D truth(-1.0, 0.0, 0.0), odometry;
    const Pose2D step(0.1, 0.0, 0.04);
    double worst = 0.0;
    for (int i = 0; i < 60; ++i) {
      LaserScan scan = world.Scan(truth, 360);
      for (float& r : scan.ranges_m) r += range_noise(rng);
      scan.stamp = SensorTimeFromSeconds(100.0 + 0.2 * i);
      const auto result =
          front_end.AddScan(scan, feed_odometry ? std::optional<Pose2D>(odometry) : std::nullopt);
      EXPECT_TRUE(result.has_value());
      worst = std::max(
          worst,
          (result->T_map_base.translation() - (Pose2D(-1, 0, 0).inverse() * truth).translation()).norm());
      truth = truth * step;
      odometry = odometry * Pose2D(0.95 * step.x(), 0.0, 0.85 * step.yaw());
    }
    EXPECT_EQ(front_end.stats().scans, 60u);
    EXPECT_GT(front_end.stats().inserted, 5u);
    return worst;
  }
};

// The worst position error over the drive, metres: measured 7.3 mm (wsdf-lm) and 22.7 / 21.6 mm (hector-gn,
// with / without odometry; GCC 12 Release), bounded at ~2.7x so that a regression shows.
double WorstErrorBound(FrontEndKind kind) { return kind == FrontEndKind::kWsdfLm ? 0.020 : 0.060; }

TEST_P(FrontEndDrive, TracksWithBiasedOdometry) {
  FrontEndOptions options;
  options.kind = GetParam();
  EXPECT_LT(FinalError(options, true), WorstErrorBound(GetParam()));
}

TEST_P(FrontEndDrive, TracksWithoutOdometry) {
  FrontEndOptions options;
  options.kind = GetParam();
  options.use_odometry = false;
  EXPECT_LT(FinalError(options, false), WorstErrorBound(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(BothFrontEnds, FrontEndDrive,
                         ::testing::Values(FrontEndKind::kWsdfLm, FrontEndKind::kHectorGn),
                         [](const ::testing::TestParamInfo<FrontEndKind>& param_info) {
                           return param_info.param == FrontEndKind::kWsdfLm ? "WsdfLm" : "HectorGn";
                         });

TEST(FrontEnd, DropsOutOfOrderScansAndCountsThem) {
  const auto world = testing::SyntheticWorld::Room();
  FrontEnd front_end(FrontEndOptions{});
  LaserScan scan = world.Scan(Pose2D());
  scan.stamp = SensorTimeFromSeconds(10.0);
  ASSERT_TRUE(front_end.AddScan(scan, Pose2D()).has_value());
  scan.stamp = SensorTimeFromSeconds(9.0);
  EXPECT_FALSE(front_end.AddScan(scan, Pose2D()).has_value());
  EXPECT_EQ(front_end.stats().out_of_order, 1u);
}

TEST(FrontEnd, SurvivesScansWithNoValidBeams) {
  FrontEnd front_end(FrontEndOptions{});
  LaserScan scan;
  scan.range_max_m = 30.0;
  scan.angle_increment_rad = 0.01;
  scan.ranges_m.assign(100, std::nanf(""));
  for (int i = 0; i < 3; ++i) {
    scan.stamp = SensorTimeFromSeconds(i);
    const auto result = front_end.AddScan(scan, Pose2D(0.1 * i, 0, 0));
    ASSERT_TRUE(result.has_value());
    EXPECT_EQ(result->filter.non_finite, 100u);
    if (i > 0) {
      EXPECT_FALSE(result->matched);
      EXPECT_NEAR(result->T_map_base.x(), 0.1 * i, 1e-9);  // the prediction is kept
    }
  }
  EXPECT_EQ(front_end.stats().filter.non_finite, 300u);
  EXPECT_EQ(front_end.stats().matches_rejected, 2u);
}

TEST(FrontEndOptions, ParsesKindNames) {
  FrontEndKind kind{};
  EXPECT_TRUE(ParseFrontEndKind("hector-gn", &kind));
  EXPECT_EQ(kind, FrontEndKind::kHectorGn);
  EXPECT_TRUE(ParseFrontEndKind("wsdf-lm", &kind));
  EXPECT_EQ(kind, FrontEndKind::kWsdfLm);
  EXPECT_FALSE(ParseFrontEndKind("gmapping", &kind));
}

}  // namespace
}  // namespace wsdf

namespace wsdf {
namespace {

TEST(FrontEnd, ImplausibleMatchIsNotInsertedIntoTheMap) {
  const auto world = testing::SyntheticWorld::Room();
  FrontEndOptions options;
  options.max_correction_m = 0.01;  // every real correction is "implausible"
  options.max_correction_rad = 0.001;
  options.try_alternative_predictions = false;
  options.motion_filter.min_distance_m = 0.0;  // insert whatever is allowed
  FrontEnd front_end(options);
  LaserScan scan = world.Scan(Pose2D());
  scan.stamp = SensorTimeFromSeconds(1.0);
  ASSERT_TRUE(front_end.AddScan(scan, Pose2D())->inserted);  // the first scan always goes in
  scan = world.Scan(Pose2D(0.3, 0.0, 0.0));
  scan.stamp = SensorTimeFromSeconds(2.0);
  const auto result = front_end.AddScan(scan, Pose2D(0.1, 0.0, 0.0));  // odometry says 0.1 m, truth 0.3 m
  ASSERT_TRUE(result.has_value());
  EXPECT_FALSE(result->matched);
  EXPECT_FALSE(result->inserted);
  EXPECT_NEAR(result->T_map_base.x(), 0.1, 1e-9);
  EXPECT_EQ(front_end.stats().inserted, 1u);
  EXPECT_EQ(front_end.stats().matches_rejected, 1u);
}

TEST(FrontEndOptions, RejectsANegativeOdometryPrior) {
  FrontEndOptions options;
  options.odometry_prior_sigma_m = -1.0;
  EXPECT_NE(options.Validate(), "");
  options.odometry_prior_sigma_m = 0.0;
  EXPECT_EQ(options.Validate(), "");
  options.odometry_prior_sigma_rad = 0.0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf
