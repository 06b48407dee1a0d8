// Google Benchmark of branch-and-bound loop-closure matching on real data: a submap of the Intel lab (the
// first 60 scans of intel-corrected at their reference poses, 5 cm cells) and a scan of it matched from a
// guess 2 m and 9° off, over a 7 m × 7 m × 30° window (±3.5 m, ±15°), against exhaustive search of the same
// discretised window. Also the full-window search (relocalisation) and building the max-pooled grids.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/front_end/scan_filter.h"
#include "core/matching/branch_and_bound_scan_matcher.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "tests/core/matching/real_submap.h"

namespace wsdf {
namespace {

constexpr std::size_t kSubmapScans = 60;
constexpr std::size_t kQueryScan = 41;

const carmen::CarmenLog& Intel() {
  static const carmen::CarmenLog log =
      carmen::ReadCarmenLog(WSDF_TEST_DATA_DIR "/carmen-corrected/intel-corrected.log.gz");
  return log;
}

const ProbabilityGrid& Submap() {
  static const ProbabilityGrid grid = testing::RealSubmapGrid(Intel(), 0, kSubmapScans);
  return grid;
}

BranchAndBoundOptions WindowOptions(int depth) {
  BranchAndBoundOptions options;
  options.window_x_m = 3.5;
  options.window_y_m = 3.5;
  options.window_yaw_rad = 0.2617993877991494;  // 15°
  options.branch_and_bound_depth = depth;
  return options;
}

std::vector<Eigen::Vector2d> QueryPoints() {
  return FilterScan(Intel().scans[kQueryScan].scan, ScanFilterOptions{}).points_sensor;
}

Pose2D Guess() {
  const Pose2D& truth = Intel().scans[kQueryScan].logged_pose;
  return Pose2D(truth.x() + 1.7, truth.y() - 1.2, truth.yaw() + 0.15);
}

void Report(benchmark::State& state, const BranchAndBoundResult& result) {
  state.counters["nodes"] = static_cast<double>(result.diagnostics.nodes_visited);
  state.counters["candidates"] = static_cast<double>(result.diagnostics.candidates);
  state.counters["angles"] = static_cast<double>(result.diagnostics.angles);
  state.counters["score"] = result.score;
  state.counters["error_cm"] =
      100.0 *
      (result.T_map_sensor.translation() - Intel().scans[kQueryScan].logged_pose.translation()).norm();
}

// Arg: tree depth.
void BM_BranchAndBound(benchmark::State& state) {
  const BranchAndBoundScanMatcher matcher(Submap(), WindowOptions(static_cast<int>(state.range(0))));
  const std::vector<Eigen::Vector2d> points = QueryPoints();
  BranchAndBoundResult result;
  for (auto _ : state) {
    result = matcher.Match(Guess(), points);
    benchmark::DoNotOptimize(result);
  }
  Report(state, result);
}
BENCHMARK(BM_BranchAndBound)->Arg(5)->Arg(7)->Unit(benchmark::kMillisecond);

void BM_Exhaustive(benchmark::State& state) {
  const BranchAndBoundScanMatcher matcher(Submap(), WindowOptions(0));
  const std::vector<Eigen::Vector2d> points = QueryPoints();
  BranchAndBoundResult result;
  for (auto _ : state) {
    result = matcher.MatchExhaustive(Guess(), points);
    benchmark::DoNotOptimize(result);
  }
  Report(state, result);
}
BENCHMARK(BM_Exhaustive)->Unit(benchmark::kMillisecond)->Iterations(2);

// Relocalisation: the whole submap at every rotation, no guess.
void BM_FullWindow(benchmark::State& state) {
  const BranchAndBoundScanMatcher matcher(Submap(), WindowOptions(7));
  const std::vector<Eigen::Vector2d> points = QueryPoints();
  BranchAndBoundResult result;
  for (auto _ : state) {
    result = matcher.MatchFullWindow(points);
    benchmark::DoNotOptimize(result);
  }
  Report(state, result);
}
BENCHMARK(BM_FullWindow)->Unit(benchmark::kMillisecond);

// Building the probability grid's max-pooled stack (once per finished submap). Arg: depth.
void BM_Precomputation(benchmark::State& state) {
  const ProbabilityGrid& grid = Submap();
  for (auto _ : state) {
    const PrecomputationGridStack stack(grid, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(stack.MemoryBytes());
  }
  state.counters["cells"] = static_cast<double>(grid.size_cells().prod());
  state.counters["bytes"] =
      static_cast<double>(PrecomputationGridStack(grid, static_cast<int>(state.range(0))).MemoryBytes());
}
BENCHMARK(BM_Precomputation)->Arg(7)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wsdf

BENCHMARK_MAIN();
