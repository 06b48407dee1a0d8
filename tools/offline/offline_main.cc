// wsdf-offline: runs the SLAM front-end over a recorded CARMEN log as fast as possible and writes the
// trajectory (TUM), the map (PGM + YAML for map_server, PNG with the trajectory) and a summary.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/localisation/saved_submap_appearance.h"
#include "core/relocalisation/bow_loop_closure_proposer.h"
#include "daemon/files/output_set.h"
#include "daemon/files/overwritten_input.h"
#include "daemon/files/tum_trajectory_file.h"
#include "daemon/files/vocabulary_file.h"
#include "daemon/map_writer.h"
#include "daemon/slam_config.h"
#include "daemon/state/slam_state_codec.h"
#include "daemon/version/build_info.h"
#include "tools/offline/localise_command.h"
#include "tools/offline/offline_runner.h"
#include "tools/offline/pcap_input.h"
#include "tools/offline/progress_bar.h"
#include "tools/offline/relocalise_benchmark_command.h"
#include "tools/offline/slam_offline_runner.h"

namespace {

double PeakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

nlohmann::json SummaryJson(const wsdf::OfflineRunReport& r, const std::string& frontend, double peak_rss_mib,
                           const nlohmann::json& slam) {
  const wsdf::ScanFilterStats& f = r.front_end.filter;
  nlohmann::json summary = {
      {"frontend", frontend},
      {"scans", r.scans},
      {"inserted", r.front_end.inserted},
      {"matches_rejected", r.front_end.matches_rejected},
      {"out_of_order", r.front_end.out_of_order},
      {"odometry_calibration",
       {{"applied", r.front_end.odometry_calibration_applied},
        {"scale", r.front_end.odometry_scale},
        {"heading_bias_deg_per_m", r.front_end.odometry_heading_bias_rad_per_m * 180.0 / std::numbers::pi},
        {"rotation_scale", 1.0 - r.front_end.odometry_rotation_scale_error}}},
      {"long_steps",
       {{"checked", r.front_end.long_steps_checked},
        {"lost", r.front_end.long_steps_lost},
        {"recovered", r.front_end.long_steps_recovered}}},
      {"data_duration_s", r.data_duration_s},
      {"front_end_wall_s", r.front_end_wall_s},
      {"real_time_factor", r.real_time_factor()},
      {"latency_ms", {{"p50", r.latency_p50_ms}, {"p99", r.latency_p99_ms}, {"max", r.latency_max_ms}}},
      {"peak_rss_mib", peak_rss_mib},
      {"map_bytes", r.map_bytes},
      {"beams",
       {{"total", f.beams},
        {"kept", f.kept},
        {"non_finite", f.non_finite},
        {"negative", f.negative},
        {"too_short", f.too_short},
        {"no_return", f.no_return},
        {"too_long", f.too_long}}}};
  if (!slam.is_null()) summary["slam"] = slam;
  return summary;
}

void PrintSummary(const wsdf::OfflineRunReport& r, const std::string& frontend, double peak_rss_mib) {
  const wsdf::ScanFilterStats& f = r.front_end.filter;
  std::printf("frontend          %s\n", frontend.c_str());
  std::printf("scans             %zu (inserted %zu, matches rejected %zu, out of order %zu)\n", r.scans,
              r.front_end.inserted, r.front_end.matches_rejected, r.front_end.out_of_order);
  if (r.front_end.long_steps_checked > 0) {
    std::printf(
        "long steps        %zu checked, %zu did not fit the submap, %zu recovered by the wide search\n",
        r.front_end.long_steps_checked, r.front_end.long_steps_lost, r.front_end.long_steps_recovered);
  }
  std::printf(
      "beams             %zu kept of %zu (non-finite %zu, negative %zu, too short %zu, no return %zu, "
      "too long %zu)\n",
      f.kept, f.beams, f.non_finite, f.negative, f.too_short, f.no_return, f.too_long);
  std::printf("data duration     %.3f s\n", r.data_duration_s);
  if (r.front_end.odometry_calibration_applied) {
    std::printf(
        "odometry          scale %.4f, heading bias %+.3f deg/m, turns scaled by %.4f (learnt by the "
        "front-end)\n",
        r.front_end.odometry_scale, r.front_end.odometry_heading_bias_rad_per_m * 180.0 / std::numbers::pi,
        1.0 - r.front_end.odometry_rotation_scale_error);
  }
  std::printf("front-end wall    %.3f s  (real-time factor %.1fx)\n", r.front_end_wall_s,
              r.real_time_factor());
  std::printf("latency per scan  p50 %.3f ms, p99 %.3f ms, max %.3f ms\n", r.latency_p50_ms, r.latency_p99_ms,
              r.latency_max_ms);
  std::printf("map memory        %.2f MiB (pyramid), peak RSS %.1f MiB\n",
              static_cast<double>(r.map_bytes) / (1024.0 * 1024.0), peak_rss_mib);
}

void PrintSlamSummary(const wsdf::SlamOfflineRunner& runner, const wsdf::OfflineRunReport& r) {
  const wsdf::SlamRunReport& s = runner.slam_report();
  const wsdf::SlamBackEndStats& b = s.back_end;
  std::printf("slam              %zu nodes, %zu submaps, %zu optimisations (%d iterations)\n", b.nodes,
              b.submaps, b.optimizations, b.optimizer_iterations);
  std::printf(
      "loop closures     tried %zu, accepted %zu, rejected %zu, left out of the last optimisation %zu "
      "(candidates over budget %zu; %zu searched in the tracked window)\n",
      b.loop_closures_tried, b.loop_closures_accepted, b.loop_closures_rejected, b.loop_closures_disabled,
      b.candidates_skipped, b.tracked_searches);
  if (b.appearance_queries > 0) {
    std::printf("by appearance     %zu submaps looked up, %zu places proposed, %zu loop closures accepted\n",
                b.appearance_queries, b.appearance_proposals, b.appearance_closures);
  }
  std::printf("back-end wall     %.3f s (optimisation %.3f s, constraint search %.3f s)\n", s.back_end_wall_s,
              s.optimization_wall_s, s.constraint_search_wall_s);
  std::printf(
      "whole run         %.3f s on %d thread%s (front-end and back-end %s); total real-time factor %.1fx\n",
      s.run_wall_s, s.threads, s.threads == 1 ? "" : "s",
      s.threads == 1 ? "one after the other" : "overlapping", s.total_real_time_factor(r.data_duration_s));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wsdf-offline: run the wsdf-slam front-end over a CARMEN log"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-offline"));
  std::string log_path, frontend = "wsdf-lm", config_path, trajectory_path, map_prefix, summary_json,
                        odometry_mode = "auto";
  bool no_odometry = false, print_poses = false, slam = false;
  wsdf::LocaliseCommand localise;
  std::size_t max_scans = std::numeric_limits<std::size_t>::max();
  int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 64u));
  wsdf::PcapInputRequest pcap;
  auto* log_option = app.add_option("LOG", log_path, "CARMEN log (FLASER/ROBOTLASER1/ODOM; plain or gzip)")
                         ->check(CLI::ExistingFile);
  auto* pcap_option = app.add_option("--pcap", pcap.pcap, "RoboSense capture instead of a CARMEN log")
                          ->check(CLI::ExistingFile)
                          ->excludes(log_option);
  app.add_option("--candump", pcap.candump, "with --pcap: candump log of the IMU + wheel CAN frames")
      ->check(CLI::ExistingFile)
      ->needs(pcap_option);
  app.add_option("--can-map", pcap.can_map, "with --candump: CAN configuration (config/can/*.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--lidar-model", pcap.lidar_model, "with --pcap: rs16 or helios16p (else the config's)");
  app.add_option("--daemon-config", pcap.daemon_config,
                 "with --pcap: wsdf-slamd.yaml whose lidar/projection/can/front_end sections apply")
      ->check(CLI::ExistingFile);
  app.add_option("--frontend", frontend, "front-end: wsdf-lm (the paper's) or hector-gn (baseline)")
      ->check(CLI::IsMember({"wsdf-lm", "hector-gn"}));
  auto* slam_flag =
      app.add_flag("--slam", slam, "run the whole SLAM system: submaps, loop closure, pose graph");
  std::string save_state;
  auto* save_state_option = app.add_option("--save-state", save_state,
                                           "with --slam: save the map (submaps + pose graph) to this file")
                                ->needs(slam_flag);
  std::string state_vocabulary;
  app.add_option(
         "--state-vocabulary", state_vocabulary,
         "with --save-state: also save each submap's description for relocalisation (features and bag "
         "of words in this vocabulary, e.g. config/vocabulary/wsdf-orb-k10d3.voc), so that "
         "--localise --relocalise-vocabulary with the same vocabulary need not describe the map again")
      ->needs(save_state_option)
      ->check(CLI::ExistingFile);
  std::string loop_closure_vocabulary;
  app.add_option("--loop-closure-vocabulary", loop_closure_vocabulary,
                 "with --slam: also look every finished submap up by appearance in this bag-of-words "
                 "vocabulary (e.g. config/vocabulary/wsdf-orb-k10d3.voc), so that loops are closed "
                 "wherever the estimate has drifted to")
      ->needs(slam_flag)
      ->check(CLI::ExistingFile);
  wsdf::AddLocaliseOptions(app, slam_flag, &localise);
  std::string relocalise_benchmark;
  auto* benchmark_option =
      app.add_option(
             "--relocalise-benchmark", relocalise_benchmark,
             "issue 9's relocalisation benchmark with this vocabulary (e.g. "
             "config/vocabulary/wsdf-orb-k10d3.voc): a --slam run's first-half map, every 2nd "
             "second-half scan near it relocalised with no prior, brute force on every 3rd; prints the "
             "JSON summary; --trajectory gets the reference (the --slam poses); wsdf-reloc-bench has "
             "every setting")
          ->check(CLI::ExistingFile)
          ->excludes(slam_flag)
          ->excludes("--localise")
          ->excludes("--load-state");
  std::size_t brute_force_every = 3;
  app.add_option("--brute-force-every", brute_force_every,
                 "with --relocalise-benchmark: brute force over every submap on every n-th query (0: none)")
      ->needs(benchmark_option);
  app.add_option(
         "--threads", threads,
         "with --slam: threads (1: all on one; more: the back-end on its own thread and its loop-closure "
         "searches spread over this many; the output is the same)")
      ->check(CLI::Range(1, 64));
  app.add_flag("--no-odometry", no_odometry, "ignore odometry (constant-velocity prediction)");
  app.add_option("--config", config_path,
                 "YAML configuration (front_end, slam and localisation sections, config/wsdf.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--trajectory", trajectory_path, "output trajectory, TUM format")->required();
  app.add_option("--map", map_prefix,
                 "output map prefix: PREFIX.pgm, PREFIX.yaml, PREFIX.png (required, except with --localise)");
  app.add_option("--odometry-source", odometry_mode, "auto, laser (FLASER triple), odom (ODOM lines) or none")
      ->check(CLI::IsMember({"auto", "laser", "odom", "none"}));
  app.add_option("--max-scans", max_scans, "process at most this many scans");
  app.add_option("--summary-json", summary_json, "also write the summary as JSON");
  app.add_flag("--print-poses", print_poses, "print every pose (stamp x y yaw_deg) as it is estimated");
  CLI11_PARSE(app, argc, argv);
  if (log_path.empty() && !pcap.enabled()) {
    std::fprintf(stderr, "wsdf-offline: give a CARMEN LOG or --pcap CAPTURE\n");
    return 2;
  }
  const bool benchmark = !relocalise_benchmark.empty();
  if ((localise.enabled() || benchmark) != map_prefix.empty()) {
    std::fprintf(stderr, map_prefix.empty() ? "wsdf-offline: --map is required\n"
                         : localise.enabled()
                             ? "wsdf-offline: --localise writes no map: leave out --map\n"
                             : "wsdf-offline: --relocalise-benchmark writes no map: leave out --map\n");
    return 2;
  }

  wsdf::SlamSystemOptions slam_options;   // its front_end: the options of both modes
  wsdf::LocalisationConfig localisation;  // --localise
  std::optional<wsdf::DaemonConfig> pcap_config;
  if (pcap.enabled()) {
    std::string error;
    pcap_config = wsdf::ResolvePcapInputConfig(pcap, &error);
    if (!pcap_config) {
      std::fprintf(stderr, "wsdf-offline: %s\n", error.c_str());
      return 2;
    }
    // The daemon's front-end and SLAM back-end, unless --config says otherwise.
    slam_options = pcap_config->slam;
    slam_options.front_end = pcap_config->front_end;
    localisation = pcap_config->localisation;
  }
  wsdf::FrontEndOptions& options = slam_options.front_end;
  if (!config_path.empty()) {
    const auto errors = wsdf::LoadSlamOptionsFile(config_path, {}, &slam_options, &localisation);
    for (const std::string& error : errors) std::fprintf(stderr, "wsdf-offline: %s\n", error.c_str());
    if (!errors.empty()) return 2;
  }
  if (app.count("--frontend") > 0 || config_path.empty()) wsdf::ParseFrontEndKind(frontend, &options.kind);
  if (no_odometry) options.use_odometry = false;
  if (const std::string error = options.Validate(); !error.empty()) {
    std::fprintf(stderr, "wsdf-offline: invalid options: %s\n", error.c_str());
    return 2;
  }

  // Every output is reserved before the run and committed all or none after it (a typo fails now).
  wsdf::OutputSet outputs;
  std::string error;
  std::vector<std::string> output_paths{trajectory_path};
  if (!localise.enabled() && !benchmark)
    for (const std::string& name : wsdf::MapFileNames(map_prefix)) output_paths.push_back(name);
  if (!summary_json.empty()) output_paths.push_back(summary_json);
  if (!save_state.empty()) output_paths.push_back(save_state);
  // An output that names an input would replace it: `--config run.yaml --map run` writes run.yaml.
  const std::vector<wsdf::NamedInput> inputs{{"LOG", log_path},
                                             {"--pcap", pcap.pcap},
                                             {"--candump", pcap.candump},
                                             {"--can-map", pcap.can_map},
                                             {"--daemon-config", pcap.daemon_config},
                                             {"--config", config_path},
                                             {"--load-state", localise.load_state},
                                             {"--relocalise-vocabulary", localise.relocalise_vocabulary},
                                             {"--state-vocabulary", state_vocabulary},
                                             {"--loop-closure-vocabulary", loop_closure_vocabulary},
                                             {"--relocalise-benchmark", relocalise_benchmark}};
  for (const std::string& path : output_paths) {
    if (const wsdf::NamedInput* input = wsdf::OverwrittenInput(path, inputs)) {
      std::fprintf(stderr, "wsdf-offline: output %s is the %s input %s: refusing to overwrite it\n",
                   path.c_str(), input->option.c_str(), input->path.c_str());
      return 2;
    }
  }
  for (const std::string& path : output_paths) {
    if (!outputs.Add(path, &error)) {
      std::fprintf(stderr, "wsdf-offline: %s\n", error.c_str());
      return 1;
    }
  }

  wsdf::carmen::CarmenLog log;
  try {
    wsdf::carmen::CarmenReaderOptions reader_options;
    reader_options.odometry = *wsdf::carmen::ParseCarmenOdometryMode(odometry_mode);
    log = pcap.enabled() ? wsdf::ReadPcapInputOrThrow(pcap, *pcap_config)
                         : wsdf::carmen::ReadCarmenLog(log_path, reader_options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wsdf-offline: %s\n", e.what());
    return 2;
  }
  if (log.scans.empty()) {
    std::fprintf(stderr, "wsdf-offline: %s: no laser scans in the log\n", log_path.c_str());
    return 2;
  }

  // An option's vocabulary file, if given; false (said on stderr) if it cannot be read.
  const auto load_vocabulary = [&error](const std::string& path, const char* option,
                                        std::shared_ptr<const wsdf::Vocabulary>* vocabulary) {
    if (path.empty() || (*vocabulary = wsdf::LoadVocabularyFile(path, &error))) return true;
    std::fprintf(stderr, "wsdf-offline: %s: %s\n", option, error.c_str());
    return false;
  };
  std::shared_ptr<const wsdf::Vocabulary> description_vocabulary, proposal_vocabulary, benchmark_vocabulary;
  if (!load_vocabulary(state_vocabulary, "--state-vocabulary", &description_vocabulary) ||
      !load_vocabulary(loop_closure_vocabulary, "--loop-closure-vocabulary", &proposal_vocabulary) ||
      !load_vocabulary(relocalise_benchmark, "--relocalise-benchmark", &benchmark_vocabulary))
    return 2;
  if (benchmark) {
    return wsdf::RunRelocaliseBenchmarkCommand(log, slam_options, benchmark_vocabulary, relocalise_benchmark,
                                               brute_force_every, max_scans, trajectory_path, summary_json,
                                               &outputs);
  }
  if (localise.enabled()) {
    return wsdf::RunLocaliseCommand(localise, log, slam_options, localisation, max_scans, trajectory_path,
                                    summary_json, &outputs);
  }
  const auto on_scan =
      [&, progress = std::make_shared<wsdf::ProgressBar>(stderr, std::min(log.scans.size(), max_scans))](
          std::size_t done, std::size_t, const wsdf::FrontEndResult& result) {
        progress->Update(done);
        if (print_poses) {
          std::printf("pose %.6f %.4f %.4f %.3f\n", wsdf::ToSeconds(result.stamp), result.T_map_base.x(),
                      result.T_map_base.y(), result.T_map_base.yaw() * 180.0 / std::numbers::pi);
        }
      };
  wsdf::OfflineRunner runner(options, max_scans);
  wsdf::SlamOfflineRunner slam_runner(slam_options, max_scans, threads);
  if (proposal_vocabulary) {
    slam_runner.SetLoopClosureProposer(std::make_shared<wsdf::BowLoopClosureProposer>(
        proposal_vocabulary, wsdf::BowLoopClosureProposer::DefaultOptions()));
  }
  wsdf::SlamState state;
  if (slam)
    slam_runner.Run(log, on_scan, save_state.empty() ? nullptr : &state);
  else
    runner.Run(log, on_scan);
  std::size_t described = 0;
  if (description_vocabulary) {
    // The options --localise uses, so that its loader takes these descriptions.
    const wsdf::Relocaliser describer(description_vocabulary, localisation.appearance.relocaliser);
    described = wsdf::DescribeSubmaps(describer, &state);
  }
  const auto& trajectory = slam ? slam_runner.trajectory() : runner.trajectory();
  const wsdf::OfflineRunReport& report = slam ? slam_runner.report() : runner.report();

  std::vector<wsdf::Pose2D> poses;
  for (const wsdf::StampedPose2D& p : trajectory) poses.push_back(p.pose);
  const wsdf::MapImage map = slam ? slam_runner.RenderMap(log) : runner.RenderMap(log);
  const double peak_rss_mib = PeakRssMiB();
  const std::string kind(wsdf::ToString(options.kind));
  const nlohmann::json summary =
      SummaryJson(report, kind, peak_rss_mib, slam ? slam_runner.SummaryJson() : nlohmann::json());
  if (!outputs.Stage(trajectory_path, wsdf::FormatTumTrajectory(trajectory), &error) ||
      !wsdf::StageMapFiles(map, poses, map_prefix, &outputs, &error) ||
      (!summary_json.empty() && !outputs.Stage(summary_json, summary.dump(2) + "\n", &error)) ||
      (!save_state.empty() && !outputs.Stage(save_state, wsdf::EncodeSlamState(state), &error)) ||
      !outputs.Commit(&error)) {
    std::fprintf(stderr, "wsdf-offline: %s\n", error.c_str());
    return 1;
  }
  PrintSummary(report, kind, peak_rss_mib);
  if (slam) PrintSlamSummary(slam_runner, report);
  std::printf("wrote             %s, %s.{pgm,yaml,png}\n", trajectory_path.c_str(), map_prefix.c_str());
  if (!save_state.empty())
    std::printf("saved state       %s (%zu submaps, %zu nodes, %zu submaps described%s%s)\n",
                save_state.c_str(), state.submaps.size(), state.nodes.size(), described,
                described > 0 ? " with " : "", state.vocabulary_id.c_str());
  return 0;
}
