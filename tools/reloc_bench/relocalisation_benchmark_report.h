#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/relocalisation/query_map_builder.h"
#include "core/relocalisation/relocaliser.h"
#include "core/relocalisation/vocabulary.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "tools/reloc_bench/relocalisation_benchmark.h"

namespace wsdf {

/// What one relocalisation benchmark runs (docs/BENCHMARKS.md §13), besides the log and its reference run.
struct RelocBenchRequest {
  RelocaliserOptions relocaliser;
  QueryMapOptions query;  ///< The query maps (the log's front-end, the submaps' grid).
  RelocBenchOptions bench;
  /// Logs of other buildings: every other_every-th of their scans is queried, and none may be accepted.
  std::vector<const carmen::CarmenLog*> other_logs;
  std::size_t other_every = 10;
};

struct RelocBenchReport {
  /// words, map_submaps, map_first_half_end_scan, map_features, queries, database_build_s, bow {queries,
  /// accepted, ambiguous, not_found, accepted_corroborated, too_few_features, success_0.1m_2deg,
  /// success_0.3m_3deg, wrong_accepted, time_ms, cpu_ms, query_map_build_ms}; with brute force also
  /// brute_force and speed_up_median; with other logs false_relocalisation.
  nlohmann::json summary;
  std::vector<QueryOutcome> outcomes;        ///< The log's queries.
  std::vector<QueryOutcome> other_outcomes;  ///< The other logs' queries.
};

/// The benchmark: a Relocaliser over the reference run's first-half submaps, its queries (SelectQueries),
/// brute force on some of them, and the other logs' queries. Used by wsdf-reloc-bench and by
/// wsdf-offline --relocalise-benchmark.
RelocBenchReport RunRelocBench(const carmen::CarmenLog& log, const ReferenceRun& run,
                               const std::shared_ptr<const Vocabulary>& vocabulary,
                               const RelocBenchRequest& request);

/// One JSON line of --per-query: the answer, its timings and every candidate (with, where the query has a
/// reference pose, the errors of its RANSAC hypothesis and of its branch-and-bound pose).
nlohmann::json PerQueryLine(const QueryOutcome& o, const RelocBenchOptions& bench);

}  // namespace wsdf
