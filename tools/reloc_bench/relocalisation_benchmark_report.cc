#include "tools/reloc_bench/relocalisation_benchmark_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace wsdf {
namespace {

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  return values[index];
}

nlohmann::json Summarise(const std::vector<QueryOutcome>& outcomes, bool brute) {
  std::size_t n = 0, accepted = 0, ambiguous = 0, ok_tight = 0, ok_loose = 0, corroborated = 0,
              too_few_features = 0;
  std::vector<double> times_ms, build_ms, cpu_ms;
  for (const QueryOutcome& o : outcomes) {
    if (brute && !o.brute_force.has_value()) continue;
    const RelocalisationResult& r = brute ? *o.brute_force : o.result;
    const double e_m = brute ? o.brute_error_m : o.error_m, e_deg = brute ? o.brute_error_deg : o.error_deg;
    ++n;
    accepted += r.status == RelocalisationStatus::kAccepted;
    ambiguous += r.status == RelocalisationStatus::kAmbiguous;
    corroborated += r.status == RelocalisationStatus::kAccepted && r.corroborating_submap_id >= 0;
    too_few_features += r.diagnostics.too_few_features;
    ok_tight += e_m >= 0.0 && e_m <= 0.1 && e_deg <= 2.0;
    ok_loose += e_m >= 0.0 && e_m <= 0.3 && e_deg <= 3.0;
    times_ms.push_back(r.diagnostics.total_ms);
    build_ms.push_back(o.build_ms);
    if (!brute) cpu_ms.push_back(o.cpu_ms);
  }
  const double dn = n > 0 ? static_cast<double>(n) : 1.0;
  return {{"queries", n},
          {"accepted", accepted},
          {"ambiguous", ambiguous},
          {"not_found", n - accepted - ambiguous},
          {"accepted_corroborated", corroborated},
          {"too_few_features", too_few_features},
          {"success_0.1m_2deg", static_cast<double>(ok_tight) / dn},
          {"success_0.3m_3deg", static_cast<double>(ok_loose) / dn},
          {"wrong_accepted", accepted - ok_loose},
          {"time_ms", {{"median", Percentile(times_ms, 0.5)}, {"p95", Percentile(times_ms, 0.95)}}},
          {"cpu_ms", {{"median", Percentile(cpu_ms, 0.5)}, {"p95", Percentile(cpu_ms, 0.95)}}},
          {"query_map_build_ms", {{"median", Percentile(build_ms, 0.5)}}}};
}

}  // namespace

/// One JSON line of --per-query: the answer, its timings and every candidate (with, where the query has a
/// reference pose, the errors of its RANSAC hypothesis and of its branch-and-bound pose).
nlohmann::json PerQueryLine(const QueryOutcome& o, const RelocBenchOptions& bench) {
  nlohmann::json line = {{"scan", o.scan},
                         {"status", ToString(o.result.status)},
                         {"score", o.result.score},
                         {"confidence", o.result.confidence},
                         {"error_m", o.error_m},
                         {"error_deg", o.error_deg},
                         {"total_ms", o.result.diagnostics.total_ms},
                         {"extract_ms", o.result.diagnostics.extract_ms},
                         {"verify_ms", o.result.diagnostics.verify_ms},
                         {"ransac_ms", o.result.diagnostics.ransac_ms},
                         {"whole_submap_searches", o.result.diagnostics.whole_submap_searches},
                         {"whole_submap_ms", o.result.diagnostics.whole_submap_ms},
                         {"cpu_ms", o.cpu_ms},
                         {"skipped_no_hypothesis", o.result.diagnostics.skipped_no_hypothesis},
                         {"query_features", o.result.diagnostics.query_features},
                         {"too_few_features", o.result.diagnostics.too_few_features},
                         {"corroborating_submap", o.result.corroborating_submap_id}};
  nlohmann::json candidates = nlohmann::json::array();
  for (const auto& c : o.result.diagnostics.candidates) {
    nlohmann::json cj = {{"submap", c.submap_id},
                         {"bow", c.bow_score},
                         {"matches", c.descriptor_matches},
                         {"inliers", c.inliers},
                         {"hypothesis", c.has_hypothesis},
                         {"searched", c.searched},
                         {"whole_submap", c.whole_submap},
                         {"whole_submap_pose", c.whole_submap_pose},
                         {"score", c.match_score},
                         {"found", c.found},
                         {"ms", c.verify_ms}};
    if (c.found) cj["found_pose"] = {c.T_global_sensor.x(), c.T_global_sensor.y(), c.T_global_sensor.yaw()};
    if (o.has_reference) {
      // Errors of the RANSAC hypothesis and of the pose that branch and bound found (in base frame).
      const auto error = [&](const Pose2D& T_global_sensor, const char* prefix) {
        const Pose2D delta = o.reference.inverse() * (T_global_sensor * bench.T_base_sensor.inverse());
        cj[std::string(prefix) + "_error_m"] = delta.translation().norm();
        cj[std::string(prefix) + "_error_deg"] =
            std::abs(NormalizeAngle(delta.yaw())) * 180.0 / std::numbers::pi;
      };
      if (c.has_hypothesis) error(c.T_global_sensor_hypothesis, "hypothesis");
      if (c.found) error(c.T_global_sensor, "found");
    }
    candidates.push_back(cj);
  }
  line["candidates"] = candidates;
  if (o.brute_force.has_value())
    line["brute_force"] = {{"status", ToString(o.brute_force->status)},
                           {"error_m", o.brute_error_m},
                           {"submap", o.brute_force->submap_id},
                           {"total_ms", o.brute_force->diagnostics.total_ms}};
  return line;
}

RelocBenchReport RunRelocBench(const carmen::CarmenLog& log, const ReferenceRun& run,
                               const std::shared_ptr<const Vocabulary>& vocabulary,
                               const RelocBenchRequest& request) {
  const auto db_start = std::chrono::steady_clock::now();
  Relocaliser relocaliser(vocabulary, request.relocaliser);
  std::size_t features = 0;
  for (const auto& [submap, T_global_grid] : run.map_submaps)
    features += relocaliser.AddSubmap(submap, T_global_grid);
  const double db_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - db_start).count();
  const QueryMapBuilder builder(request.query);
  const RelocBenchOptions& bench = request.bench;
  const std::vector<std::size_t> queries = SelectQueries(run, bench);
  RelocBenchReport report;
  report.outcomes = RunQueries(log, run, queries, relocaliser, builder, bench);
  const std::vector<QueryOutcome>& outcomes = report.outcomes;

  nlohmann::json& summary = report.summary;
  summary = {{"words", vocabulary->num_words()},
             {"map_submaps", run.map_submaps.size()},
             {"map_first_half_end_scan", run.first_half_end},
             {"map_features", features},
             {"queries", queries.size()},
             {"database_build_s", db_s},
             {"bow", Summarise(outcomes, false)}};
  if (bench.brute_force_every > 0) {
    summary["brute_force"] = Summarise(outcomes, true);
    // Speed-up on the same queries.
    std::vector<double> bow_ms, brute_ms;
    for (const auto& o : outcomes)
      if (o.brute_force.has_value()) {
        bow_ms.push_back(o.result.diagnostics.total_ms);
        brute_ms.push_back(o.brute_force->diagnostics.total_ms);
      }
    const double bow_median = Percentile(bow_ms, 0.5);
    summary["speed_up_median"] = bow_median > 0.0 ? Percentile(brute_ms, 0.5) / bow_median : 0.0;
  }
  if (!request.other_logs.empty()) {
    std::vector<QueryOutcome>& others = report.other_outcomes;
    for (const carmen::CarmenLog* other_log : request.other_logs) {
      const carmen::CarmenLog& other = *other_log;
      ReferenceRun none;
      none.T_global_base.assign(other.scans.size(), Pose2D());
      none.has_pose.assign(other.scans.size(), 0);
      std::vector<std::size_t> other_queries;
      for (std::size_t i = bench.window_scans; i < other.scans.size(); i += request.other_every)
        other_queries.push_back(i);
      RelocBenchOptions other_bench = bench;
      other_bench.brute_force_every = 0;
      auto o = RunQueries(other, none, other_queries, relocaliser, builder, other_bench);
      others.insert(others.end(), o.begin(), o.end());
    }
    summary["false_relocalisation"] = Summarise(others, false);
  }
  return report;
}

}  // namespace wsdf
