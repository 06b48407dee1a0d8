#include "tools/offline/localise_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/localisation/bow_relocalisation_candidate_source.h"
#include "core/localisation/localiser.h"
#include "core/relocalisation/vocabulary.h"
#include "core/slam/slam_system.h"
#include "daemon/files/text_file_lines.h"
#include "daemon/files/tum_trajectory_file.h"
#include "daemon/files/vocabulary_file.h"
#include "daemon/state/slam_state_file.h"
#include "tools/offline/localisation_offline_runner.h"

namespace wsdf {

void AddLocaliseOptions(CLI::App& app, CLI::Option* slam_flag, LocaliseCommand* command) {
  auto* load = app.add_option("--load-state", command->load_state, "a map saved with --slam --save-state")
                   ->check(CLI::ExistingFile);
  auto* localise = app.add_flag("--localise", command->localise,
                                "localise the log against the loaded map (the map is never changed)")
                       ->needs(load)
                       ->excludes(slam_flag);
  load->needs(localise);
  auto* pose = app.add_option("--initial-pose", command->initial_pose,
                              "with --localise: start at X_M Y_M YAW_DEG (else: search the whole map)")
                   ->expected(3)
                   ->needs(localise);
  app.add_flag("--initial-pose-from-map", command->initial_pose_from_map,
               "with --localise: start at the map's first node (a log replayed against its own map)")
      ->needs(localise)
      ->excludes(pose);
  app.add_option("--kidnap-at", command->kidnap_at_s,
                 "with --localise: leave out the scans from this many seconds into the log ...")
      ->needs(localise);
  app.add_option("--kidnap-duration", command->kidnap_duration_s,
                 "... for this long, and hold the odometry still over the gap (a kidnapped robot)")
      ->needs(localise)
      ->check(CLI::NonNegativeNumber);
  app.add_option("--repeat", command->repeat,
                 "with --localise: replay the log N times (memory must stay flat)")
      ->needs(localise)
      ->check(CLI::Range(1, 1000));
  app.add_option(
         "--relocalise-vocabulary", command->relocalise_vocabulary,
         "with --localise: a lost robot relocalises by appearance over the whole map (bag of words "
         "with this vocabulary, e.g. config/vocabulary/wsdf-orb-k10d3.voc) instead of near its last pose")
      ->needs(localise)
      ->check(CLI::ExistingFile);
}

int RunLocaliseCommand(const LocaliseCommand& command, const carmen::CarmenLog& log,
                       const SlamSystemOptions& configured, const LocalisationConfig& localisation,
                       std::size_t max_scans, const std::string& trajectory_path,
                       const std::string& summary_json, OutputSet* outputs) {
  const auto load_start = std::chrono::steady_clock::now();
  const FrontEndOptions expected = SlamSystem::WithSubmaps(configured);  // what --slam would build
  SlamState map;
  std::string error;
  // `expected` as the base: what a file written before some option existed does not say is as built.
  if (!LoadSlamStateFile(command.load_state, expected, &map, &error)) {
    std::fprintf(stderr, "wsdf-offline: %s\n", error.c_str());
    return 2;
  }
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
  if (const std::string difference = MapShapeDifference(expected, map.front_end); !difference.empty())
    std::fprintf(stderr, "wsdf-offline: the map imposes its own shape (configured vs saved: %s)\n",
                 difference.c_str());

  LocalisationRunRequest request;
  request.max_scans = max_scans;
  if (command.initial_pose.size() == 3) {
    request.initial_T_global_base = Pose2D(command.initial_pose[0], command.initial_pose[1],
                                           command.initial_pose[2] * std::numbers::pi / 180.0);
  } else if (command.initial_pose_from_map && !map.nodes.empty()) {
    request.initial_T_global_base = map.nodes.front().T_global_base;
  }
  request.kidnap_at_s = command.kidnap_at_s;
  request.kidnap_duration_s = command.kidnap_duration_s;
  request.repeat = command.repeat;
  std::unique_ptr<RelocalisationCandidateSource> candidates;
  double database_build_ms = -1.0;
  std::size_t database_words = 0;
  std::size_t submaps_from_map = 0;
  if (!command.relocalise_vocabulary.empty()) {
    const std::shared_ptr<const Vocabulary> vocabulary =
        LoadVocabularyFile(command.relocalise_vocabulary, &error);
    if (!vocabulary) {
      std::fprintf(stderr, "wsdf-offline: %s\n", error.c_str());
      return 2;
    }
    database_words = vocabulary->num_words();
    auto bow = std::make_unique<BowRelocalisationCandidateSource>(map, vocabulary, localisation.appearance);
    database_build_ms = bow->database_build_ms();
    submaps_from_map = bow->submaps_from_map();
    if (!bow->why_described().empty())
      std::printf("relocalisation    submaps described afresh: %s\n", bow->why_described().c_str());
    candidates = std::move(bow);
  }
  LocalisationOfflineRunner runner(map, localisation.localiser, std::move(candidates));
  runner.Run(log, request);

  const std::uintmax_t state_bytes = std::filesystem::file_size(command.load_state);
  nlohmann::json summary = runner.SummaryJson();
  summary["state"] = {{"file_bytes", state_bytes},
                      {"load_s", load_s},
                      {"submaps", map.submaps.size()},
                      {"nodes", map.nodes.size()}};
  summary["frontend"] = std::string(ToString(map.front_end.kind));
  if (database_build_ms >= 0.0)
    summary["relocalisation"] = {{"source", "bag-of-words"},
                                 {"vocabulary", command.relocalise_vocabulary},
                                 {"words", database_words},
                                 {"database_build_ms", database_build_ms},
                                 {"submaps_described_in_map", submaps_from_map}};
  if (!outputs->Stage(trajectory_path, FormatTumTrajectory(runner.trajectory()), &error) ||
      (!summary_json.empty() && !outputs->Stage(summary_json, summary.dump(2) + "\n", &error)) ||
      !outputs->Commit(&error)) {
    std::fprintf(stderr, "wsdf-offline: %s\n", error.c_str());
    return 1;
  }
  const LocaliserStats& s = runner.stats();
  std::printf("state             %s: %ju bytes, %zu submaps, %zu nodes, loaded in %.3f s\n",
              command.load_state.c_str(), state_bytes, map.submaps.size(), map.nodes.size(), load_s);
  std::printf(
      "localisation      %zu scans, %zu tracked, %zu lost episodes, %zu relocalisations (%zu dropped, %zu "
      "searches)\n",
      s.scans, s.tracked, s.lost_episodes, s.relocalisations, s.relocalisations_dropped,
      s.relocalisation_searches);
  for (std::size_t p = 0; p < runner.passes().size(); ++p) {
    const LocalisationPassReport& pass = runner.passes()[p];
    std::printf("pass %-3zu          %.3f s wall (real-time factor %.1fx), %zu tracked, peak RSS %.1f MiB\n",
                p + 1, pass.wall_s, pass.wall_s > 0.0 ? runner.data_duration_s() / pass.wall_s : 0.0,
                pass.tracked, pass.peak_rss_mib);
  }
  if (database_build_ms >= 0.0)
    std::printf("relocalisation    bag of words (%zu words), database of %zu submaps built in %.1f ms\n",
                database_words, map.submaps.size(), database_build_ms);
  if (command.kidnap_duration_s > 0.0)
    std::printf("kidnapped         lost after %d scans, tracking again after %d scans\n",
                runner.scans_to_lost(), runner.scans_to_recover());
  std::printf("wrote             %s\n", trajectory_path.c_str());
  return 0;
}

}  // namespace wsdf
