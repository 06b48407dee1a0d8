#include "daemon/files/evaluation_report.h"

#include <gtest/gtest.h>

namespace wsdf {
namespace {

RelationsMetricResult SampleResult() {
  RelationsMetricResult result;
  result.all.matched = 10;
  result.all.unmatched = 2;
  result.all.translation_m.mean = 1.5;
  result.all.translation_m.std_dev = 0.25;
  result.all.translation_m.max = 3.0;
  result.long_relations.matched = 1;
  return result;
}

TEST(EvaluationReportTest, RelationsTableShowsCountsAndErrors) {
  const std::string report = FormatRelationsReport(SampleResult(), {});
  EXPECT_NE(report.find("10 matched, 2 unmatched"), std::string::npos) << report;
  EXPECT_NE(report.find("1.5000 +/- 0.2500 (max 3.0000)"), std::string::npos) << report;
  EXPECT_NE(report.find("long relations (|t2 - t1| > 20 s)"), std::string::npos) << report;
  EXPECT_EQ(report.find("baseline"), std::string::npos);
}

TEST(EvaluationReportTest, RelationsTableShowsBaselineBeside) {
  RelationsMetricResult baseline;
  baseline.all.translation_m.mean = 1.681;
  const std::string report = FormatRelationsReport(SampleResult(), {}, baseline);
  EXPECT_NE(report.find("baseline"), std::string::npos);
  EXPECT_NE(report.find("1.6810 +/- "), std::string::npos) << report;
}

TEST(EvaluationReportTest, RelationsJsonHasEstimateAndBaseline) {
  const nlohmann::json json = RelationsReportToJson(SampleResult(), {}, SampleResult());
  EXPECT_EQ(json["metric"], "relations");
  EXPECT_EQ(json["estimate"]["all"]["matched"], 10);
  EXPECT_EQ(json["estimate"]["all"]["unmatched"], 2);
  EXPECT_DOUBLE_EQ(json["estimate"]["all"]["translation_m"]["mean"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(json["baseline"]["all"]["translation_m"]["std"].get<double>(), 0.25);
  EXPECT_EQ(json["estimate"]["long"]["matched"], 1);
  EXPECT_DOUBLE_EQ(json["options"]["long_relation_threshold_s"].get<double>(), 20.0);
  EXPECT_FALSE(RelationsReportToJson(SampleResult(), {}).contains("baseline"));
}

TEST(EvaluationReportTest, AteReportAndJson) {
  AteResult result;
  result.matched = 7;
  result.translation_m.rmse = 0.125;
  result.rotation_deg.rmse = 1.5;
  result.T_reference_estimate = Pose2D(1, 2, 0);
  AteOptions options;
  options.alignment = AteAlignment::kFirstPose;
  const std::string report = FormatAteReport(result, options);
  EXPECT_NE(report.find("first pose"), std::string::npos);
  EXPECT_NE(report.find("0.1250"), std::string::npos) << report;
  const nlohmann::json json = AteReportToJson(result, options);
  EXPECT_EQ(json["matched"], 7);
  EXPECT_EQ(json["options"]["alignment"], "first_pose");
  EXPECT_DOUBLE_EQ(json["translation_m"]["rmse"].get<double>(), 0.125);
  EXPECT_DOUBLE_EQ(json["rotation_deg"]["rmse"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(json["alignment"]["y_m"].get<double>(), 2.0);
}

}  // namespace
}  // namespace wsdf
