#include "core/evaluation/relations_metric.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180.0 / kPi;

TrajectoryIndex Estimate() {
  return TrajectoryIndex(
      {{0.0, Pose2D(0, 0, 0)}, {1.0, Pose2D(1, 0, kPi / 2)}, {2.0, Pose2D(1, 1, kPi / 2)}});
}

// Estimated relations: 0->1 = (1, 0, pi/2); 1->2 = (1, 0, 0); 2->0 = (-1, 1, -pi/2).
std::vector<Relation> HandMadeRelations() {
  return {
      {0.0, 1.0, Pose2D(1, 0, kPi / 2)},              // Exact.
      {1.0, 2.0, Pose2D(1, 0.5, 0.1)},                // 0.5 m, 0.1 rad off.
      {2.0, 0.0, Pose2D(-0.7, 1.4, -kPi / 2 + 0.2)},  // t2 < t1; 0.5 m, 0.2 rad off; long (> 1.5 s).
      {0.0, 25.0, Pose2D(0, 0, 0)},                   // No estimate at 25 s; long.
  };
}

RelationsMetricOptions Options() {
  RelationsMetricOptions options;
  options.long_relation_threshold_s = 1.5;
  return options;
}

TEST(RelationsMetricTest, ScoresHandMadeRelations) {
  const RelationsMetricResult result = ComputeRelationsMetric(HandMadeRelations(), Estimate(), Options());
  EXPECT_EQ(result.all.matched, 3u);
  EXPECT_EQ(result.all.unmatched, 1u);
  EXPECT_NEAR(result.all.translation_m.mean, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(result.all.translation_m.std_dev, std::sqrt(1.0 / 18.0), 1e-12);
  EXPECT_NEAR(result.all.translation_m.max, 0.5, 1e-12);
  EXPECT_NEAR(result.all.translation_sq_m2.mean, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(result.all.rotation_deg.mean, 0.1 * kRadToDeg, 1e-9);
  EXPECT_NEAR(result.all.rotation_deg.max, 0.2 * kRadToDeg, 1e-9);
  EXPECT_NEAR(result.all.rotation_sq_deg2.mean, (0.01 + 0.04) / 3.0 * kRadToDeg * kRadToDeg, 1e-9);
}

TEST(RelationsMetricTest, ReportsLongRelationsSeparately) {
  const RelationsMetricResult result = ComputeRelationsMetric(HandMadeRelations(), Estimate(), Options());
  EXPECT_EQ(result.long_relations.matched, 1u);
  EXPECT_EQ(result.long_relations.unmatched, 1u);
  EXPECT_NEAR(result.long_relations.translation_m.mean, 0.5, 1e-12);
  EXPECT_NEAR(result.long_relations.rotation_deg.mean, 0.2 * kRadToDeg, 1e-9);
  EXPECT_EQ(result.long_relations.translation_m.std_dev, 0.0);
}

TEST(RelationsMetricTest, RotationErrorWrapsAroundPi) {
  const TrajectoryIndex estimate({{0.0, Pose2D(0, 0, 0)}, {1.0, Pose2D(0, 0, -kPi + 0.05)}});
  const std::vector<Relation> relations = {{0.0, 1.0, Pose2D(0, 0, kPi - 0.05)}};
  const RelationsMetricResult result = ComputeRelationsMetric(relations, estimate, {});
  EXPECT_NEAR(result.all.rotation_deg.mean, 0.1 * kRadToDeg, 1e-9);
}

TEST(RelationsMetricTest, MatchesStampsOnlyWithinTolerance) {
  const std::vector<Relation> relations = {{0.005, 1.0, Pose2D(1, 0, kPi / 2)},
                                           {0.02, 1.0, Pose2D(1, 0, kPi / 2)}};
  const RelationsMetricResult result = ComputeRelationsMetric(relations, Estimate(), {});
  EXPECT_EQ(result.all.matched, 1u);
  EXPECT_EQ(result.all.unmatched, 1u);
  EXPECT_EQ(result.long_relations.matched + result.long_relations.unmatched, 0u);
}

TEST(RelationsMetricTest, NoRelationsGiveEmptyResult) {
  const RelationsMetricResult result = ComputeRelationsMetric({}, Estimate(), {});
  EXPECT_EQ(result.all.matched, 0u);
  EXPECT_EQ(result.all.translation_m.count, 0u);
}

TEST(RelationsMetricTest, OptionsValidate) {
  EXPECT_EQ(RelationsMetricOptions{}.Validate(), "");
  RelationsMetricOptions options;
  options.max_time_difference_s = -1.0;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.long_relation_threshold_s = std::nan("");
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf
