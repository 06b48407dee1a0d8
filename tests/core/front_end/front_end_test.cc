#include "core/front_end/front_end.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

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

TEST(FrontEndOptions, TheRotationPriorFallsWithTheOdometryStep) {
  FrontEndOptions options;
  options.match_prior_rotation_weight = 0.1;
  options.match_prior_rotation_falloff_m = 0.0;
  EXPECT_DOUBLE_EQ(options.MatchPriorRotationWeight(0.0), 0.1);  // no falloff: one weight for every step
  EXPECT_DOUBLE_EQ(options.MatchPriorRotationWeight(2.0), 0.1);
  options.match_prior_rotation_falloff_m = 0.1;
  EXPECT_DOUBLE_EQ(options.MatchPriorRotationWeight(0.0), 0.1);
  EXPECT_DOUBLE_EQ(options.MatchPriorRotationWeight(0.1), 0.1 / 4.0);
  EXPECT_DOUBLE_EQ(options.MatchPriorRotationWeight(0.9), 0.1 / 100.0);
  EXPECT_EQ(options.Validate(), "");
  options.match_prior_rotation_falloff_m = -0.1;
  EXPECT_EQ(options.Validate(), "match_prior_rotation_falloff_m must be >= 0");
}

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

TEST(FrontEnd, LearnsTheOdometrysScaleAndHeadingBiasWhileDriving) {
  // Odometry that reports 4 % too much distance and turns 3°/m too far; one lap of a 5.5 m × 5 m rectangle
  // with rounded corners round the room's pillar (straight steps and turns, so that a bias per metre and a
  // rotation scale error can be told apart).
  const auto world = testing::SyntheticWorld::Room();
  FrontEndOptions options;
  options.odometry_calibration.enabled = true;
  FrontEnd front_end(options);
  const double bias_rad_per_m = 3.0 * std::numbers::pi / 180.0;
  std::vector<Pose2D> steps;
  for (const std::size_t straight : {50u, 45u, 50u, 45u}) {
    steps.insert(steps.end(), straight, Pose2D(0.1, 0.0, 0.0));
    // A quarter turn of radius 0.5 m in 8 steps.
    const double turn_rad = std::numbers::pi / 16.0;
    steps.insert(
        steps.end(), 8,
        Pose2D(Eigen::Vector2d(0.5 * std::sin(turn_rad), 0.5 * (1.0 - std::cos(turn_rad))), turn_rad));
  }
  const Pose2D start(0.0, -2.0, 0.0);
  Pose2D truth = start, odometry;
  double worst_m = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    LaserScan scan = world.Scan(truth, 360);
    scan.stamp = SensorTimeFromSeconds(100.0 + 0.2 * static_cast<double>(i));
    const auto result = front_end.AddScan(scan, odometry);
    ASSERT_TRUE(result.has_value());
    worst_m = std::max(worst_m,
                       (result->T_map_base.translation() - (start.inverse() * truth).translation()).norm());
    truth = truth * steps[i];
    const double distance_m = 1.04 * steps[i].translation().norm();
    odometry = odometry * Pose2D(1.04 * steps[i].translation(), steps[i].yaw() + bias_rad_per_m * distance_m);
  }
  const FrontEndStats& stats = front_end.stats();
  ASSERT_TRUE(stats.odometry_calibration_applied);
  EXPECT_NEAR(stats.odometry_scale, 1.0 / 1.04, 0.01);
  EXPECT_NEAR(stats.odometry_heading_bias_rad_per_m, bias_rad_per_m, 0.5 * std::numbers::pi / 180.0);
  EXPECT_NEAR(stats.odometry_rotation_scale_error, 0.0, 0.03);
  EXPECT_EQ(front_end.odometry_calibrator().scale(), stats.odometry_scale);
  EXPECT_LT(worst_m, 0.03);
}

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

// One step of 1.5 m whose odometry turned 12° more than the robot did, matched on the finest level only (a
// narrow basin, as in the cluttered, partly seen scenes of the corrected logs, where the pyramid's coarse
// levels do not widen it enough): the odometry guess converges beside the truth; the guess turned back by
// 10° converges onto it. Returns the front-end's result for the second scan.
FrontEndResult StepWithHeadingError(FrontEndOptions options, double heading_error_rad) {
  const auto world = testing::SyntheticWorld::Room();
  options.wsdf_lm.levels = 1;
  FrontEnd front_end(options);
  LaserScan scan = world.Scan(Pose2D());
  scan.stamp = SensorTimeFromSeconds(1.0);
  EXPECT_TRUE(front_end.AddScan(scan, Pose2D())->inserted);
  const Pose2D truth(1.5, 0.3, 0.1);
  scan = world.Scan(truth);
  scan.stamp = SensorTimeFromSeconds(2.0);
  const Pose2D odometry(truth.x(), truth.y(), truth.yaw() + heading_error_rad);
  const FrontEndResult result = *front_end.AddScan(scan, odometry);
  EXPECT_TRUE(result.matched);
  return result;
}

double HeadingErrorDeg(const FrontEndResult& result) {
  return std::abs((Pose2D(1.5, 0.3, 0.1).inverse() * result.T_map_base).yaw()) * 180.0 / std::numbers::pi;
}

constexpr double kTwelveDegrees = 12.0 * std::numbers::pi / 180.0;

TEST(FrontEnd, RotationHypothesesRecoverAHeadingErrorOfTheOdometry) {
  const FrontEndResult with = StepWithHeadingError(FrontEndOptions(), kTwelveDegrees);
  EXPECT_EQ(with.prediction, PredictionSource::kRotatedOdometry);
  EXPECT_LT(HeadingErrorDeg(with), 0.2);  // measured 0.06°
  // The control: without the hypotheses the same step ends off (measured 0.96°; 0.27° with the in-match
  // odometry prior, which here holds the translation exactly, so the control leaves it out too).
  FrontEndOptions off;
  off.rotation_hypotheses_rad.clear();
  off.match_prior_translation_weight = 0.0;
  const FrontEndResult without = StepWithHeadingError(off, kTwelveDegrees);
  EXPECT_EQ(without.prediction, PredictionSource::kOdometry);
  EXPECT_GT(HeadingErrorDeg(without), 0.5);
}

TEST(FrontEnd, RotationHypothesesWaitForEnoughMotion) {
  // Thresholds above the step's 1.5 m and 17°: the hypotheses are not tried, as if they were off.
  FrontEndOptions options;
  options.rotation_hypotheses_min_motion_m = 2.0;
  options.rotation_hypotheses_min_motion_rad = 0.5;
  const FrontEndResult result = StepWithHeadingError(options, kTwelveDegrees);
  FrontEndOptions off;
  off.rotation_hypotheses_rad.clear();
  const FrontEndResult without = StepWithHeadingError(off, kTwelveDegrees);
  EXPECT_EQ(result.prediction, without.prediction);
  EXPECT_EQ(result.T_map_base.x(), without.T_map_base.x());
  EXPECT_EQ(result.T_map_base.yaw(), without.T_map_base.yaw());
}

// One step of ~4 m (scans dropped) whose odometry ended `odometry_error` off (by default 1.2 m to the side
// and turned by 35°), with submaps (the wide search needs a submap's occupancy grid). Returns the result for
// the second scan.
FrontEndResult LongStepWithOdometryError(
    const FrontEndOptions& base, FrontEndStats* stats,
    const Pose2D& odometry_error = Pose2D(0.3, 1.2, 35.0 * std::numbers::pi / 180.0)) {
  const auto world = testing::SyntheticWorld::Room();
  FrontEndOptions options = base;
  options.submaps.scans_per_submap = 20;
  FrontEnd front_end(options);
  LaserScan scan;
  for (int i = 0; i < 5; ++i) {  // a few scans, so that the submap's walls are certain
    const Pose2D pose(0.3 * i, 0.0, 0.0);
    scan = world.Scan(pose);
    scan.stamp = SensorTimeFromSeconds(1.0 + i);
    EXPECT_TRUE(front_end.AddScan(scan, pose)->inserted);
  }
  const Pose2D truth(4.5, 1.5, 0.5);
  scan = world.Scan(truth);
  scan.stamp = SensorTimeFromSeconds(20.0);
  const FrontEndResult result = *front_end.AddScan(scan, truth * odometry_error);
  *stats = front_end.stats();
  return result;
}

TEST(FrontEnd, TheWideSearchRecoversALongStepWithALargeOdometryError) {
  FrontEndOptions options;
  options.wide_search.min_motion_m = 2.0;
  // In this small room the match beside the truth still reaches the default 0.1 (walls are never far; the
  // default was chosen on the drifting logs, docs/BENCHMARKS.md §9.12), the truth scores above 0.5.
  options.wide_search.min_score = 0.3;
  FrontEndStats stats;
  const FrontEndResult with = LongStepWithOdometryError(options, &stats);
  EXPECT_EQ(with.prediction, PredictionSource::kWideSearch);
  EXPECT_TRUE(with.matched);
  const Pose2D error = Pose2D(4.5, 1.5, 0.5).inverse() * with.T_map_base;
  EXPECT_LT(error.translation().norm(), 0.05);
  EXPECT_LT(std::abs(error.yaw()), 0.01);
  EXPECT_EQ(stats.long_steps_checked, 1u);
  EXPECT_EQ(stats.long_steps_lost, 1u);
  EXPECT_EQ(stats.long_steps_recovered, 1u);
  // The control: without it the same step ends far off; and a threshold above the step leaves it off.
  for (const double min_motion_m : {0.0, 6.0}) {
    options.wide_search.min_motion_m = min_motion_m;
    const FrontEndResult without = LongStepWithOdometryError(options, &stats);
    EXPECT_NE(without.prediction, PredictionSource::kWideSearch);
    EXPECT_GT((Pose2D(4.5, 1.5, 0.5).inverse() * without.T_map_base).translation().norm(), 0.3);
    EXPECT_EQ(stats.long_steps_checked, 0u);
  }
}

// Where the front-end's own match fits the submap, the wide search leaves it alone (a corridor's other end
// may fit as well, and over 51 drifting logs the search was wrong in 163 of 176 such disagreements).
TEST(FrontEnd, TheWideSearchKeepsAMatchThatFits) {
  const Pose2D small_error(0.1, -0.1, 5.0 * std::numbers::pi / 180.0);
  FrontEndOptions on;
  on.wide_search.min_motion_m = 2.0;
  on.wide_search.min_score = 0.3;
  FrontEndStats on_stats, off_stats;
  const FrontEndResult with = LongStepWithOdometryError(on, &on_stats, small_error);
  const FrontEndResult without = LongStepWithOdometryError(FrontEndOptions(), &off_stats, small_error);
  EXPECT_EQ(on_stats.long_steps_checked, 1u);
  EXPECT_EQ(on_stats.long_steps_lost, 0u);
  EXPECT_EQ(with.prediction, without.prediction);
  EXPECT_EQ(with.T_map_base.x(), without.T_map_base.x());
  EXPECT_EQ(with.T_map_base.yaw(), without.T_map_base.yaw());
  EXPECT_LT((Pose2D(4.5, 1.5, 0.5).inverse() * with.T_map_base).translation().norm(), 0.05);
}

// The robot stood still while its odometry jumped by `jump_m`: only the no-motion alternative finds the
// truth. Returns the result for the second scan.
FrontEndResult StandStillWithOdometryJump(const FrontEndOptions& options, double jump_m) {
  const auto world = testing::SyntheticWorld::Room();
  FrontEnd front_end(options);
  LaserScan scan = world.Scan(Pose2D());
  scan.stamp = SensorTimeFromSeconds(1.0);
  EXPECT_TRUE(front_end.AddScan(scan, Pose2D())->inserted);
  scan.stamp = SensorTimeFromSeconds(2.0);
  return *front_end.AddScan(scan, Pose2D(jump_m, 0.0, 0.0));
}

TEST(FrontEnd, TheNoMotionAlternativeIsTriedOnlyBelowTheOdometryStepLimit) {
  FrontEndOptions options;
  ASSERT_DOUBLE_EQ(options.no_motion_max_odometry_step_m, 1.0);
  // By default a 2 m jump is taken as motion: the no-motion guess is not tried, and the scan ends off.
  const FrontEndResult by_default = StandStillWithOdometryJump(options, 2.0);
  EXPECT_NE(by_default.prediction, PredictionSource::kPreviousPose);
  EXPECT_GT(by_default.T_map_base.translation().norm(), 0.5);
  // With the limit above the jump, or off, the no-motion guess is tried and finds the truth (to 4.4 cm
  // measured: the in-match odometry prior pulls it toward the jumped odometry).
  for (const double limit_m : {3.0, 0.0}) {
    options.no_motion_max_odometry_step_m = limit_m;
    const FrontEndResult tried = StandStillWithOdometryJump(options, 2.0);
    EXPECT_EQ(tried.prediction, PredictionSource::kPreviousPose);
    EXPECT_LT(tried.T_map_base.translation().norm(), 0.1);
  }
  options.no_motion_max_odometry_step_m = -1.0;
  EXPECT_EQ(options.Validate(), "no_motion_max_odometry_step_m must be >= 0");
}

TEST(FrontEndOptions, RejectsRotationHypothesesOutOfRange) {
  FrontEndOptions options;
  options.rotation_hypotheses_rad = {0.0};
  EXPECT_NE(options.Validate(), "");
  options.rotation_hypotheses_rad = {std::numbers::pi};
  EXPECT_NE(options.Validate(), "");
  options.rotation_hypotheses_rad = {0.5};
  options.rotation_hypotheses_min_motion_m = -1.0;
  EXPECT_NE(options.Validate(), "");
}

TEST(FrontEndOptions, RejectsANegativeOdometryPrior) {
  FrontEndOptions options;
  options.odometry_prior_sigma_m = -1.0;
  EXPECT_NE(options.Validate(), "");
  options.odometry_prior_sigma_m = 0.0;
  EXPECT_EQ(options.Validate(), "");
  options.odometry_prior_sigma_rad = 0.0;
  EXPECT_NE(options.Validate(), "");
  options.odometry_prior_sigma_rad = 0.1;
  options.match_prior_translation_weight = -0.1;
  EXPECT_NE(options.Validate(), "");
  options.match_prior_translation_weight = 0.0;
  options.match_prior_rotation_weight = -0.1;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf
