#include "tools/offline/relocalise_benchmark_command.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/stamped_pose2d.h"
#include "daemon/files/tum_trajectory_file.h"
#include "tools/reloc_bench/relocalisation_benchmark.h"
#include "tools/reloc_bench/relocalisation_benchmark_report.h"

namespace wsdf {

int RunRelocaliseBenchmarkCommand(const carmen::CarmenLog& log, const SlamSystemOptions& options,
                                  const std::shared_ptr<const Vocabulary>& vocabulary,
                                  const std::string& vocabulary_path, std::size_t brute_force_every,
                                  std::size_t max_scans, const std::string& trajectory_path,
                                  const std::string& summary_json, OutputSet* outputs) {
  const auto start = std::chrono::steady_clock::now();
  const ReferenceRun run = BuildReferenceRun(log, options, /*slam=*/true, max_scans);
  const double reference_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RelocBenchRequest request;
  request.relocaliser.top_k = 16;
  request.bench.query_every = 2;
  request.bench.brute_force_every = brute_force_every;
  request.bench.T_base_sensor = options.front_end.T_base_sensor;
  request.query = QueryMapOptions::ForMap(SlamSystem::WithSubmaps(options), 0.25);  // the map's submaps' grid
  const RelocBenchReport report = RunRelocBench(log, run, vocabulary, request);
  nlohmann::json summary = report.summary;
  summary["vocabulary"] = vocabulary_path;
  summary["reference_run_s"] = reference_s;
  std::vector<StampedPose2D> reference;
  for (std::size_t i = 0; i < run.T_global_base.size(); ++i)
    if (run.has_pose[i] != 0) reference.push_back({log.scans[i].ipc_timestamp_s, run.T_global_base[i]});
  const std::string text = summary.dump(2) + "\n";
  std::string error;
  if (!outputs->Stage(trajectory_path, FormatTumTrajectory(reference), &error) ||
      (!summary_json.empty() && !outputs->Stage(summary_json, text, &error)) || !outputs->Commit(&error)) {
    std::fprintf(stderr, "wsdf-offline: %s\n", error.c_str());
    return 1;
  }
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace wsdf
