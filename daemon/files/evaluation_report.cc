#include "daemon/files/evaluation_report.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <numbers>

namespace wsdf {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string Printf(const char* format, double a, double b, double c) {
  std::array<char, 128> buffer{};
  std::snprintf(buffer.data(), buffer.size(), format, a, b, c);
  return std::string(buffer.data());
}

// "1.6810 ± 5.2900 (max 22.9700)"
std::string MeanStdMax(const SummaryStatistics& summary) {
  return Printf("%.4f +/- %.4f (max %.4f)", summary.mean, summary.std_dev, summary.max);
}

std::string Row(const char* label, const std::string& estimate, const std::optional<std::string>& baseline) {
  std::string row = "  " + std::string(label);
  row.resize(24, ' ');
  row += estimate;
  if (baseline) {
    row.resize(std::max<std::size_t>(row.size(), 64), ' ');
    row += *baseline;
  }
  return row + "\n";
}

std::string SubsetBlock(const char* title, const RelationErrors& errors,
                        const std::optional<RelationErrors>& base) {
  const auto column = [&](auto render) -> std::optional<std::string> {
    return base ? std::optional<std::string>(render(*base)) : std::nullopt;
  };
  const auto counts = [](const RelationErrors& e) {
    return std::to_string(e.matched) + " matched, " + std::to_string(e.unmatched) + " unmatched";
  };
  std::string block = std::string(title) + "\n";
  block += Row("relations", counts(errors), column(counts));
  block += Row("abs trans (m)", MeanStdMax(errors.translation_m),
               column([](const RelationErrors& e) { return MeanStdMax(e.translation_m); }));
  block += Row("sq trans (m^2)", MeanStdMax(errors.translation_sq_m2),
               column([](const RelationErrors& e) { return MeanStdMax(e.translation_sq_m2); }));
  block += Row("abs rot (deg)", MeanStdMax(errors.rotation_deg),
               column([](const RelationErrors& e) { return MeanStdMax(e.rotation_deg); }));
  block += Row("sq rot (deg^2)", MeanStdMax(errors.rotation_sq_deg2),
               column([](const RelationErrors& e) { return MeanStdMax(e.rotation_sq_deg2); }));
  return block;
}

nlohmann::json SummaryToJson(const SummaryStatistics& summary) {
  return {{"count", summary.count}, {"mean", summary.mean},     {"std", summary.std_dev},
          {"rmse", summary.rmse},   {"median", summary.median}, {"min", summary.min},
          {"max", summary.max}};
}

nlohmann::json ErrorsToJson(const RelationErrors& errors) {
  return {{"matched", errors.matched},
          {"unmatched", errors.unmatched},
          {"translation_m", SummaryToJson(errors.translation_m)},
          {"translation_sq_m2", SummaryToJson(errors.translation_sq_m2)},
          {"rotation_deg", SummaryToJson(errors.rotation_deg)},
          {"rotation_sq_deg2", SummaryToJson(errors.rotation_sq_deg2)}};
}

nlohmann::json ResultToJson(const RelationsMetricResult& result) {
  return {{"all", ErrorsToJson(result.all)}, {"long", ErrorsToJson(result.long_relations)}};
}

}  // namespace

std::string FormatRelationsReport(const RelationsMetricResult& result, const RelationsMetricOptions& options,
                                  const std::optional<RelationsMetricResult>& baseline) {
  std::string report = "Relations metric (Kuemmerle et al. 2009), mean +/- std (population), max\n";
  if (baseline) report += Row("", "estimate", std::string("baseline"));
  report += SubsetBlock("all relations", result.all,
                        baseline ? std::optional<RelationErrors>(baseline->all) : std::nullopt);
  const std::string long_title =
      "long relations (|t2 - t1| > " + Printf("%g", options.long_relation_threshold_s, 0.0, 0.0) + " s)";
  report += SubsetBlock(long_title.c_str(), result.long_relations,
                        baseline ? std::optional<RelationErrors>(baseline->long_relations) : std::nullopt);
  return report;
}

nlohmann::json RelationsReportToJson(const RelationsMetricResult& result,
                                     const RelationsMetricOptions& options,
                                     const std::optional<RelationsMetricResult>& baseline) {
  nlohmann::json json = {{"metric", "relations"},
                         {"options",
                          {{"max_time_difference_s", options.max_time_difference_s},
                           {"long_relation_threshold_s", options.long_relation_threshold_s}}},
                         {"estimate", ResultToJson(result)}};
  if (baseline) json["baseline"] = ResultToJson(*baseline);
  return json;
}

std::string FormatAteReport(const AteResult& result, const AteOptions& options) {
  std::string report = "Absolute trajectory error (";
  report += options.alignment == AteAlignment::kFirstPose ? "aligned on the first pose"
                                                          : "SE(2) least-squares aligned";
  report += ")\n";
  report +=
      Row("poses",
          std::to_string(result.matched) + " matched, " + std::to_string(result.unmatched) + " unmatched",
          std::nullopt);
  report += Row("trans rmse (m)", Printf("%.4f", result.translation_m.rmse, 0.0, 0.0), std::nullopt);
  report += Row("trans mean (m)", Printf("%.4f", result.translation_m.mean, 0.0, 0.0), std::nullopt);
  report += Row("trans median (m)", Printf("%.4f", result.translation_m.median, 0.0, 0.0), std::nullopt);
  report += Row("trans max (m)", Printf("%.4f", result.translation_m.max, 0.0, 0.0), std::nullopt);
  report += Row("rot rmse (deg)", Printf("%.4f", result.rotation_deg.rmse, 0.0, 0.0), std::nullopt);
  return report;
}

nlohmann::json AteReportToJson(const AteResult& result, const AteOptions& options) {
  const Pose2D& T = result.T_reference_estimate;
  return {{"metric", "ate"},
          {"options",
           {{"max_time_difference_s", options.max_time_difference_s},
            {"alignment", options.alignment == AteAlignment::kFirstPose ? "first_pose" : "least_squares"}}},
          {"matched", result.matched},
          {"unmatched", result.unmatched},
          {"alignment", {{"x_m", T.x()}, {"y_m", T.y()}, {"yaw_deg", T.yaw() * kRadToDeg}}},
          {"translation_m", SummaryToJson(result.translation_m)},
          {"rotation_deg", SummaryToJson(result.rotation_deg)}};
}

}  // namespace wsdf
