// wsdf-reloc-bench: the relocalisation benchmark of issue 9 (docs/BENCHMARKS.md §11). Builds a map from the
// first half of a CARMEN log (with --slam by default), relocalises every k-th scan of the second half that
// lies near the first half's trajectory with no prior (bag of words + full-window branch and bound), compares
// with the run's own pose, and in the same run brute-forces branch and bound over every submap on a subset;
// queries from other logs count false relocalisations. Prints a JSON summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // GCC 12 flags CLI11's own string code.
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop
#include <nlohmann/json.hpp>

#include "core/relocalisation/vocabulary.h"
#include "daemon/files/text_file_lines.h"
#include "daemon/files/vocabulary_file.h"
#include "daemon/state/slam_state_file.h"
#include "daemon/version/build_info.h"
#include "tools/reloc_bench/relocalisation_benchmark.h"

namespace {

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  return values[index];
}

nlohmann::json Summarise(const std::vector<wsdf::QueryOutcome>& outcomes, bool brute) {
  std::size_t n = 0, accepted = 0, ambiguous = 0, ok_tight = 0, ok_loose = 0, corroborated = 0,
              too_few_features = 0;
  std::vector<double> times_ms, build_ms, cpu_ms;
  for (const wsdf::QueryOutcome& o : outcomes) {
    if (brute && !o.brute_force.has_value()) continue;
    const wsdf::RelocalisationResult& r = brute ? *o.brute_force : o.result;
    const double e_m = brute ? o.brute_error_m : o.error_m, e_deg = brute ? o.brute_error_deg : o.error_deg;
    ++n;
    accepted += r.status == wsdf::RelocalisationStatus::kAccepted;
    ambiguous += r.status == wsdf::RelocalisationStatus::kAmbiguous;
    corroborated += r.status == wsdf::RelocalisationStatus::kAccepted && r.corroborating_submap_id >= 0;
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

/// One JSON line of --per-query: the answer, its timings and every candidate (with, where the query has a
/// reference pose, the errors of its RANSAC hypothesis and of its branch-and-bound pose).
nlohmann::json PerQueryLine(const wsdf::QueryOutcome& o, const wsdf::RelocBenchOptions& bench) {
  nlohmann::json line = {{"scan", o.scan},
                         {"status", wsdf::ToString(o.result.status)},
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
      const auto error = [&](const wsdf::Pose2D& T_global_sensor, const char* prefix) {
        const wsdf::Pose2D delta = o.reference.inverse() * (T_global_sensor * bench.T_base_sensor.inverse());
        cj[std::string(prefix) + "_error_m"] = delta.translation().norm();
        cj[std::string(prefix) + "_error_deg"] =
            std::abs(wsdf::NormalizeAngle(delta.yaw())) * 180.0 / std::numbers::pi;
      };
      if (c.has_hypothesis) error(c.T_global_sensor_hypothesis, "hypothesis");
      if (c.found) error(c.T_global_sensor, "found");
    }
    candidates.push_back(cj);
  }
  line["candidates"] = candidates;
  if (o.brute_force.has_value())
    line["brute_force"] = {{"status", wsdf::ToString(o.brute_force->status)},
                           {"error_m", o.brute_error_m},
                           {"submap", o.brute_force->submap_id},
                           {"total_ms", o.brute_force->diagnostics.total_ms}};
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Relocalisation benchmark: bag of words + branch and bound against brute force"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-reloc-bench"));
  std::string log_path, vocabulary_path, per_query_path;
  std::vector<std::string> other_logs;
  bool front_end_only = false;
  std::size_t max_scans = 1'000'000;
  wsdf::RelocBenchOptions bench;
  wsdf::RelocaliserOptions reloc;
  reloc.verification.max_range_m = 15.0;
  reloc.verification.min_score = 0.4;
  std::size_t other_every = 10;
  app.add_option("log", log_path, "CARMEN log to build the map from")->required()->check(CLI::ExistingFile);
  app.add_option("--vocabulary", vocabulary_path, "Vocabulary file")->required()->check(CLI::ExistingFile);
  app.add_option("--query-every", bench.query_every, "Every k-th scan of the second half")
      ->capture_default_str();
  app.add_option("--window-scans", bench.window_scans, "Scans per query map")->capture_default_str();
  app.add_option("--brute-force-every", bench.brute_force_every, "Brute force on every n-th query (0: never)")
      ->capture_default_str();
  app.add_option("--max-queries", bench.max_queries, "Limit (0: all)")->capture_default_str();
  app.add_option("--max-scans", max_scans, "Use only the first scans of the log")->capture_default_str();
  app.add_option("--top-k", reloc.top_k, "Candidates verified")->capture_default_str();
  app.add_option("--accept-score", reloc.accept_score, "Branch-and-bound score to accept")
      ->capture_default_str();
  app.add_option("--min-score", reloc.verification.min_score, "Branch-and-bound min score")
      ->capture_default_str();
  double point_spacing_m = 0.25;
  app.add_option("--point-spacing", point_spacing_m, "Verification points: one per square of this size, m");
  app.add_option("--max-range", reloc.verification.max_range_m, "Verification points up to this range, m");
  app.add_option("--margin", reloc.ambiguity_margin, "Ambiguity margin")->capture_default_str();
  app.add_option("--corroboration-min-score", reloc.corroboration_min_score,
                 "Below the accept score: accept a pose two submaps agree on at this score (0: off)")
      ->capture_default_str();
  app.add_option("--min-query-features", reloc.min_query_features,
                 "Queries with fewer features are not looked up (0: all are)")
      ->capture_default_str();
  app.add_option("--max-features", reloc.features.max_features, "Features per map")->capture_default_str();
  app.add_flag("--unknown-as-free", reloc.features.unknown_as_free,
               "Render unknown cells white (walls only)");
  bool full_window = false;
  app.add_flag("--full-window", full_window,
               "No geometric verification: full-window branch and bound over the top-k (the old path)");
  app.add_option("--max-verified", reloc.max_verified, "Candidates searched after RANSAC")
      ->capture_default_str();
  app.add_option("--min-inliers", reloc.geometry.min_inliers, "RANSAC inliers needed")->capture_default_str();
  app.add_option("--inlier-radius", reloc.geometry.inlier_radius_m, "RANSAC inlier radius, m")
      ->capture_default_str();
  app.add_option("--ratio", reloc.geometry.ratio, "Descriptor ratio test")->capture_default_str();
  app.add_option("--ransac-iterations", reloc.geometry.ransac_iterations,
                 "RANSAC samples (all pairs if fewer)")
      ->capture_default_str();
  app.add_option("--max-hamming", reloc.geometry.max_hamming, "Descriptor distance limit")
      ->capture_default_str();
  app.add_option("--window-m", reloc.hypothesis_window_m, "Branch-and-bound window around the hypothesis, m")
      ->capture_default_str();
  app.add_option("--whole-submap-candidates", reloc.whole_submap_candidates,
                 "When nothing is accepted: submaps searched whole at the walls' rotations (0: off)")
      ->capture_default_str();
  app.add_option("--whole-submap-rotations", reloc.whole_submap_rotations,
                 "Rotation peaks of the walls' direction histograms tried (each also + 180 deg)")
      ->capture_default_str();
  app.add_option("--other-logs", other_logs, "Logs whose queries must not relocalise in this map")
      ->check(CLI::ExistingFile);
  app.add_option("--other-every", other_every, "Every n-th scan of the other logs")->capture_default_str();
  app.add_flag("--front-end-only", front_end_only, "Reference run without the back-end (local frame)");
  std::string state_path;
  app.add_option("--state", state_path,
                 "Instead of a SLAM run: a state saved by wsdf-offline LOG --slam --save-state FILE")
      ->check(CLI::ExistingFile);
  app.add_option("--per-query", per_query_path, "Write one JSON line per query here");
  CLI11_PARSE(app, argc, argv);
  reloc.geometric_verification = !full_window;
  if (const std::string e = reloc.Validate(); !e.empty()) {
    std::cerr << "wsdf-reloc-bench: " << e << "\n";
    return 2;
  }
  std::string error;
  const std::shared_ptr<const wsdf::Vocabulary> vocabulary =
      wsdf::LoadVocabularyFile(vocabulary_path, &error);
  if (!vocabulary) {
    std::cerr << "wsdf-reloc-bench: " << error << "\n";
    return 1;
  }
  wsdf::carmen::CarmenLog log;
  try {
    log = wsdf::carmen::ReadCarmenLog(log_path);
  } catch (const std::exception& e) {
    std::cerr << "wsdf-reloc-bench: " << e.what() << "\n";
    return 1;
  }
  const wsdf::SlamSystemOptions slam_options;
  const auto map_start = std::chrono::steady_clock::now();
  wsdf::ReferenceRun run;
  if (state_path.empty()) {
    run = wsdf::BuildReferenceRun(log, slam_options, !front_end_only, max_scans);
  } else {
    wsdf::SlamState state;
    if (!wsdf::LoadSlamStateFile(state_path, slam_options.front_end, &state, &error)) {
      std::cerr << "wsdf-reloc-bench: " << error << "\n";
      return 1;
    }
    run = wsdf::ReferenceRunFromState(log, state);
  }
  const double map_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - map_start).count();
  const auto db_start = std::chrono::steady_clock::now();
  wsdf::Relocaliser relocaliser(vocabulary, reloc);
  std::size_t features = 0;
  for (const auto& [submap, T_global_grid] : run.map_submaps)
    features += relocaliser.AddSubmap(submap, T_global_grid);
  const double db_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - db_start).count();
  wsdf::QueryMapOptions query_options;
  query_options.front_end = slam_options.front_end;
  query_options.grid = wsdf::SubmapOptions{}.grid;
  query_options.point_spacing_m = point_spacing_m;
  const wsdf::QueryMapBuilder builder(query_options);
  const std::vector<std::size_t> queries = wsdf::SelectQueries(run, bench);
  std::cerr << "map: " << run.map_submaps.size() << " submaps (" << features << " features) from scans < "
            << run.first_half_end << " in " << map_s << " s; " << queries.size() << " queries\n";
  const std::vector<wsdf::QueryOutcome> outcomes =
      wsdf::RunQueries(log, run, queries, relocaliser, builder, bench);

  nlohmann::json summary = {{"log", log_path},
                            {"vocabulary", vocabulary_path},
                            {"words", vocabulary->num_words()},
                            {"map_submaps", run.map_submaps.size()},
                            {"map_features", features},
                            {"reference_run_s", map_s},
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
  std::vector<wsdf::QueryOutcome> other_outcomes;
  if (!other_logs.empty()) {
    std::vector<wsdf::QueryOutcome>& others = other_outcomes;
    for (const std::string& path : other_logs) {
      const wsdf::carmen::CarmenLog other = wsdf::carmen::ReadCarmenLog(path);
      wsdf::ReferenceRun none;
      none.T_global_base.assign(other.scans.size(), wsdf::Pose2D());
      none.has_pose.assign(other.scans.size(), 0);
      std::vector<std::size_t> other_queries;
      for (std::size_t i = bench.window_scans; i < other.scans.size(); i += other_every)
        other_queries.push_back(i);
      wsdf::RelocBenchOptions other_bench = bench;
      other_bench.brute_force_every = 0;
      auto o = wsdf::RunQueries(other, none, other_queries, relocaliser, builder, other_bench);
      others.insert(others.end(), o.begin(), o.end());
    }
    summary["false_relocalisation"] = Summarise(others, false);
  }
  if (!per_query_path.empty()) {
    std::ofstream out(per_query_path);
    for (const auto& o : outcomes) out << PerQueryLine(o, bench).dump() << "\n";
    for (const auto& o : other_outcomes) {
      nlohmann::json line = PerQueryLine(o, bench);
      line["other_log"] = true;
      out << line.dump() << "\n";
    }
  }
  std::cout << summary.dump(2) << "\n";
  return 0;
}
