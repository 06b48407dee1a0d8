// Google Benchmark of the front-end: the WSDF + LM pipeline against the Hector baseline, on a synthetic
// room (match, insert) and on the first 500 scans of the real MIT CSAIL log (the whole AddScan).
#include <benchmark/benchmark.h>

#include <memory>

#include "core/front_end/front_end.h"
#include "core/front_end/scan_filter.h"
#include "core/matching/hector_gn_matcher.h"
#include "core/matching/wsdf_lm_matcher.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

std::unique_ptr<ScanToMapMatcher> MakeMatcher(FrontEndKind kind) {
  if (kind == FrontEndKind::kHectorGn) return std::make_unique<HectorGnMatcher>(HectorGnMatcherOptions{});
  return std::make_unique<WsdfLmMatcher>(WsdfLmMatcherOptions{});
}

// 361 beams over 180°, as the CSAIL SICK.
FilteredScan RoomScan(const Pose2D& pose) {
  const auto world = testing::SyntheticWorld::Room();
  return FilterScan(world.Scan(pose, 361, 3.14159265358979), ScanFilterOptions{});
}

void BM_Match(benchmark::State& state) {
  const auto kind = static_cast<FrontEndKind>(state.range(0));
  auto matcher = MakeMatcher(kind);
  const FilteredScan reference = RoomScan(Pose2D());
  matcher->Insert(reference.points_sensor, reference.ranges_m, Pose2D());
  const FilteredScan query = RoomScan(Pose2D(0.2, 0.1, 0.05));
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher->Match(query.points_sensor, Pose2D(0.28, 0.05, 0.0)));
  }
  state.SetLabel(std::string(ToString(kind)));
}
BENCHMARK(BM_Match)
    ->Arg(static_cast<int>(FrontEndKind::kWsdfLm))
    ->Arg(static_cast<int>(FrontEndKind::kHectorGn));

void BM_Insert(benchmark::State& state) {
  const auto kind = static_cast<FrontEndKind>(state.range(0));
  auto matcher = MakeMatcher(kind);
  const FilteredScan scan = RoomScan(Pose2D());
  for (auto _ : state) matcher->Insert(scan.points_sensor, scan.ranges_m, Pose2D());
  state.SetLabel(std::string(ToString(kind)));
}
BENCHMARK(BM_Insert)
    ->Arg(static_cast<int>(FrontEndKind::kWsdfLm))
    ->Arg(static_cast<int>(FrontEndKind::kHectorGn));

const carmen::CarmenLog& Csail() {
  static const carmen::CarmenLog log = carmen::ReadCarmenLog(WSDF_TEST_DATA_DIR "/carmen/mit-csail.clf");
  return log;
}

// The whole front-end (filter, predict, match, insert) per scan on real data; time per scan.
void BM_CsailAddScan(benchmark::State& state) {
  const auto kind = static_cast<FrontEndKind>(state.range(0));
  constexpr std::size_t kScans = 500;
  const carmen::CarmenLog& log = Csail();
  for (auto _ : state) {
    FrontEndOptions options;
    options.kind = kind;
    FrontEnd front_end(options);
    for (std::size_t i = 0; i < kScans; ++i) {
      benchmark::DoNotOptimize(front_end.AddScan(log.scans[i].scan, log.scans[i].odometry_pose));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kScans));
  state.SetLabel(std::string(ToString(kind)) + ", first 500 CSAIL scans");
}
BENCHMARK(BM_CsailAddScan)
    ->Arg(static_cast<int>(FrontEndKind::kWsdfLm))
    ->Arg(static_cast<int>(FrontEndKind::kHectorGn))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wsdf

BENCHMARK_MAIN();
