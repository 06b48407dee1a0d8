// A regression guard on a small real relocalisation run: the whole CSAIL log with the front-end only (no
// back-end: fast), the map from the submaps the front-end finished in the first half, queries from the second
// half relocalised with no prior against it with the shipped vocabulary (trained on the other logs). Kept out
// of the ASan run (scripts/test.sh: the front-end over the whole log at -O0 takes minutes).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/relocalisation/vocabulary.h"
#include "daemon/files/text_file_lines.h"
#include "tools/reloc_bench/relocalisation_benchmark.h"

namespace wsdf {
namespace {

// The reference is the front-end's own trajectory, which drifts: against it, right relocalisations in the
// second half are off by a steady 0.55-0.62 m around scans 1458-1490 (consecutive queries, same offset), so
// "correct" here is within 1 m / 3° (the accuracy against optimised poses is measured by wsdf-reloc-bench
// --state, BENCHMARKS §13). Measured 2026-12-15 (geometric verification, defaults): 13 of 24 accepted,
// all 13 within 1 m / 3° (0.02-0.62 m, 0.2-2.0°), none wrong; the same 13 / 0 at the final accept 0.5;
// 7-12 s in RelWithDebInfo. 2026-12-19, the defaults of §13.1-13.2 (800 features, 8 searched, accept 0.52,
// the whole-submap fallback): 23 of 24 correct, none wrong; 5.6 s in Release.
constexpr int kMinCorrect = 20;
constexpr int kMaxWrong = 0;
constexpr double kCorrectM = 1.0;
constexpr double kCorrectDeg = 3.0;

TEST(RelocalisationCsail, SecondHalfQueriesFindTheFirstHalfMap) {
  const carmen::CarmenLog log =
      carmen::ReadCarmenLog(std::string(WSDF_TEST_DATA_DIR) + "/carmen/mit-csail.clf");
  auto vocabulary = std::make_shared<Vocabulary>();
  std::string error;
  ASSERT_TRUE(
      Vocabulary::Parse(ReadTextFile(std::string(WSDF_SOURCE_DIR) + "/config/vocabulary/wsdf-orb-k10d3.voc"),
                        vocabulary.get(), &error))
      << error;
  const SlamSystemOptions options;
  const ReferenceRun run = BuildReferenceRun(log, options, /*slam=*/false, log.scans.size());
  ASSERT_GE(run.map_submaps.size(), 3u);
  RelocaliserOptions reloc;  // the defaults: geometric verification, windowed branch and bound
  reloc.top_k = 13;
  Relocaliser relocaliser(vocabulary, reloc);
  for (const auto& [submap, T_global_grid] : run.map_submaps) relocaliser.AddSubmap(submap, T_global_grid);
  QueryMapOptions query_options;
  query_options.front_end = options.front_end;
  query_options.point_spacing_m = 0.25;
  const QueryMapBuilder builder(query_options);
  RelocBenchOptions bench;
  bench.query_every = 4;
  bench.max_queries = 24;
  const std::vector<std::size_t> queries = SelectQueries(run, bench);
  ASSERT_GE(queries.size(), 24u);
  const std::vector<QueryOutcome> outcomes = RunQueries(log, run, queries, relocaliser, builder, bench);
  int correct = 0, wrong = 0;
  for (const QueryOutcome& o : outcomes) {
    if (o.result.status != RelocalisationStatus::kAccepted) continue;
    if (o.error_m <= kCorrectM && o.error_deg <= kCorrectDeg)
      ++correct;
    else
      ++wrong;
  }
  RecordProperty("correct", correct);
  RecordProperty("wrong", wrong);
  EXPECT_GE(correct, kMinCorrect) << "of " << outcomes.size();
  EXPECT_LE(wrong, kMaxWrong);
}

}  // namespace
}  // namespace wsdf
