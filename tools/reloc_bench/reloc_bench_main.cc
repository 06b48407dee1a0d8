// wsdf-reloc-bench: the relocalisation benchmark of issue 9 (docs/BENCHMARKS.md §11). Builds a map from the
// first half of a CARMEN log (with --slam by default), relocalises every k-th scan of the second half that
// lies near the first half's trajectory with no prior (bag of words + full-window branch and bound), compares
// with the run's own pose, and in the same run brute-forces branch and bound over every submap on a subset;
// queries from other logs count false relocalisations. Prints a JSON summary.
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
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
#include "tools/reloc_bench/relocalisation_benchmark_report.h"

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
  std::vector<wsdf::carmen::CarmenLog> others;
  others.reserve(other_logs.size());
  wsdf::RelocBenchRequest request;
  try {
    for (const std::string& path : other_logs) others.push_back(wsdf::carmen::ReadCarmenLog(path));
  } catch (const std::exception& e) {
    std::cerr << "wsdf-reloc-bench: " << e.what() << "\n";
    return 1;
  }
  for (const wsdf::carmen::CarmenLog& other : others) request.other_logs.push_back(&other);
  request.other_every = other_every;
  request.relocaliser = reloc;
  request.bench = bench;
  request.query = wsdf::QueryMapOptions::ForMap(slam_options.front_end, point_spacing_m);
  std::cerr << "map: from scans < " << run.first_half_end << " in " << map_s << " s\n";
  const wsdf::RelocBenchReport report = wsdf::RunRelocBench(log, run, vocabulary, request);
  nlohmann::json summary = report.summary;
  summary["log"] = log_path;
  summary["vocabulary"] = vocabulary_path;
  summary["reference_run_s"] = map_s;
  const std::vector<wsdf::QueryOutcome>& outcomes = report.outcomes;
  const std::vector<wsdf::QueryOutcome>& other_outcomes = report.other_outcomes;
  if (!per_query_path.empty()) {
    std::ofstream out(per_query_path);
    for (const auto& o : outcomes) out << wsdf::PerQueryLine(o, bench).dump() << "\n";
    for (const auto& o : other_outcomes) {
      nlohmann::json line = wsdf::PerQueryLine(o, bench);
      line["other_log"] = true;
      out << line.dump() << "\n";
    }
  }
  std::cout << summary.dump(2) << "\n";
  return 0;
}
