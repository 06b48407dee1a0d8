// A regression guard on a small real relocalisation run: the whole CSAIL log with the front-end only (no
// back-end: fast), the map from the submaps the front-end finished in the first half, queries from the second
// half relocalised with no prior against it with the shipped vocabulary (trained on the other logs). Kept out
// of the ASan run (scripts/test.sh: full-window branch and bound at -O0 takes minutes).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/relocalisation/vocabulary.h"
#include "daemon/files/text_file_lines.h"
#include "tools/reloc_bench/relocalisation_benchmark.h"

namespace wsdf {
namespace {

// Measured 2026-12-15: 4 of 4 within 0.3 m / 3° (errors 0.02-0.11 m), none wrong.
constexpr int kMinCorrect = 3;
constexpr int kMaxWrong = 0;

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
  RelocaliserOptions reloc;
  reloc.verification.max_range_m = 15.0;
  reloc.verification.min_score = 0.5;
  reloc.accept_score = 0.5;
  Relocaliser relocaliser(vocabulary, reloc);
  for (const auto& [submap, T_global_grid] : run.map_submaps) relocaliser.AddSubmap(submap, T_global_grid);
  QueryMapOptions query_options;
  query_options.front_end = options.front_end;
  query_options.point_spacing_m = 0.25;
  const QueryMapBuilder builder(query_options);
  RelocBenchOptions bench;
  bench.query_every = 8;
  bench.max_queries = 4;
  const std::vector<std::size_t> queries = SelectQueries(run, bench);
  ASSERT_GE(queries.size(), 4u);
  const std::vector<QueryOutcome> outcomes = RunQueries(log, run, queries, relocaliser, builder, bench);
  int correct = 0, wrong = 0;
  for (const QueryOutcome& o : outcomes) {
    if (o.result.status != RelocalisationStatus::kAccepted) continue;
    if (o.error_m <= 0.3 && o.error_deg <= 3.0)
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
