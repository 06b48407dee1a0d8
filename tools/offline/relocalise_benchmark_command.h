#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "core/relocalisation/vocabulary.h"
#include "core/slam/slam_system.h"
#include "daemon/files/output_set.h"
#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf {

/// `wsdf-offline LOG --relocalise-benchmark VOCABULARY`: issue 9's relocalisation benchmark
/// (docs/BENCHMARKS.md §13) on LOG with the defaults of its figures — the map from the submaps a --slam run
/// finished in the first half, every 2nd second-half scan within 1 m of the first half's trajectory
/// relocalised with no prior (RelocaliserOptions' defaults, the top 16 bag-of-words candidates), brute force
/// over every submap on every `brute_force_every`-th query (the figures: 3). Prints the JSON summary (and
/// stages it at `summary_json`), and stages the reference trajectory (the full --slam run's poses) at
/// `trajectory_path`. wsdf-reloc-bench runs the same benchmark with every setting exposed (other buildings'
/// logs, a saved state as the map, per-query output). `vocabulary` is the file
/// `vocabulary_path` names (as the summary does). Returns the exit code.
int RunRelocaliseBenchmarkCommand(const carmen::CarmenLog& log, const SlamSystemOptions& options,
                                  const std::shared_ptr<const Vocabulary>& vocabulary,
                                  const std::string& vocabulary_path, std::size_t brute_force_every,
                                  std::size_t max_scans, const std::string& trajectory_path,
                                  const std::string& summary_json, OutputSet* outputs);

}  // namespace wsdf
