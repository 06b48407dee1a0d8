#include "tools/reloc_bench/relocalisation_benchmark.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>

#include "core/front_end/front_end.h"
#include "core/slam/slam_system.h"

namespace wsdf {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

void Compare(const Pose2D& estimate, const Pose2D& reference, double* error_m, double* error_deg) {
  const Pose2D delta = reference.inverse() * estimate;
  *error_m = delta.translation().norm();
  *error_deg = std::abs(NormalizeAngle(delta.yaw())) * 180.0 / std::numbers::pi;
}

}  // namespace

ReferenceRun BuildReferenceRun(const carmen::CarmenLog& log, const SlamSystemOptions& options, bool slam,
                               std::size_t max_scans) {
  ReferenceRun run;
  const std::size_t total = std::min(log.scans.size(), max_scans);
  run.T_global_base.assign(total, Pose2D());
  run.has_pose.assign(total, 0);
  if (total == 0) return run;
  const double t_half = 0.5 * (log.scans.front().ipc_timestamp_s + log.scans[total - 1].ipc_timestamp_s);
  run.first_half_end = total;
  for (std::size_t i = 0; i < total; ++i) {
    if (log.scans[i].ipc_timestamp_s > t_half) {
      run.first_half_end = i;
      break;
    }
  }
  std::vector<std::shared_ptr<const Submap>> first_half_submaps;
  if (!slam) {
    FrontEnd fe(SlamSystem::WithSubmaps(options));
    for (std::size_t i = 0; i < total; ++i) {
      const std::optional<FrontEndResult> r = fe.AddScan(log.scans[i].scan, log.scans[i].odometry_pose);
      if (!r.has_value()) continue;
      run.T_global_base[i] = r->T_map_base;
      run.has_pose[i] = 1;
      if (r->submap_insertion.finished != nullptr && i < run.first_half_end) {
        run.map_submaps.emplace_back(r->submap_insertion.finished, Pose2D());
        run.map_scans_end = i + 1;
      }
    }
    return run;
  }
  SlamSystem system(options);
  struct Record {
    std::size_t scan;
    Pose2D T_local_base;
    std::optional<std::size_t> last_node;
  };
  std::vector<Record> records;
  std::optional<std::size_t> last_node;
  for (std::size_t i = 0; i < total; ++i) {
    const std::optional<SlamScanResult> r = system.AddScan(log.scans[i].scan, log.scans[i].odometry_pose);
    system.DoBackEndWork();
    if (!r.has_value()) continue;
    if (r->node.has_value()) last_node = r->node;
    records.push_back({i, r->front_end.T_map_base, last_node});
    if (r->front_end.submap_insertion.finished != nullptr && i < run.first_half_end) {
      first_half_submaps.push_back(r->front_end.submap_insertion.finished);
      run.map_scans_end = i + 1;
    }
  }
  system.Finish();
  const SlamBackEnd& back_end = system.back_end();
  for (const Record& record : records) {
    Pose2D pose = record.T_local_base;
    if (record.last_node.has_value()) {
      const std::size_t n = *record.last_node;
      pose = back_end.NodePose(n) * (back_end.NodeLocalPose(n).inverse() * record.T_local_base);
    }
    run.T_global_base[record.scan] = pose;
    run.has_pose[record.scan] = 1;
  }
  for (const auto& submap : first_half_submaps)
    run.map_submaps.emplace_back(submap, back_end.T_global_grid(*submap));
  return run;
}

ReferenceRun ReferenceRunFromState(const carmen::CarmenLog& log, const SlamState& state) {
  ReferenceRun run;
  const std::size_t total = log.scans.size();
  run.T_global_base.assign(total, Pose2D());
  run.has_pose.assign(total, 0);
  if (total == 0) return run;
  const double t_half = 0.5 * (log.scans.front().ipc_timestamp_s + log.scans.back().ipc_timestamp_s);
  run.first_half_end = total;
  for (std::size_t i = 0; i < total; ++i) {
    if (log.scans[i].ipc_timestamp_s > t_half) {
      run.first_half_end = i;
      break;
    }
  }
  std::map<SensorTime, std::size_t> scan_by_stamp;
  for (std::size_t i = 0; i < total; ++i) scan_by_stamp.emplace(log.scans[i].scan.stamp, i);
  std::vector<std::size_t> node_scan(state.nodes.size(), total);  // total: not in this log
  for (std::size_t n = 0; n < state.nodes.size(); ++n) {
    const auto it = scan_by_stamp.find(state.nodes[n].stamp);
    if (it == scan_by_stamp.end()) continue;
    node_scan[n] = it->second;
    run.T_global_base[it->second] = state.nodes[n].T_global_base;
    run.has_pose[it->second] = 1;
  }
  std::vector<std::size_t> count(state.submaps.size(), 0), last_scan(state.submaps.size(), 0);
  for (const PoseGraphConstraint& c : state.constraints) {
    if (c.kind != ConstraintKind::kIntraSubmap) continue;
    const auto s = static_cast<std::size_t>(c.submap.value);
    const auto n = static_cast<std::size_t>(c.to_scan.value);
    if (s >= count.size() || n >= node_scan.size()) continue;
    ++count[s];
    last_scan[s] = std::max(last_scan[s], node_scan[n]);
  }
  const auto full = static_cast<std::size_t>(std::max(1, state.front_end.submaps.scans_per_submap));
  for (std::size_t s = 0; s < state.submaps.size(); ++s) {
    if (count[s] < full || last_scan[s] >= run.first_half_end) continue;
    run.map_submaps.emplace_back(state.submaps[s].submap, state.submaps[s].T_global_grid());
    run.map_scans_end = std::max(run.map_scans_end, last_scan[s] + 1);
  }
  return run;
}

std::vector<std::size_t> SelectQueries(const ReferenceRun& run, const RelocBenchOptions& options) {
  std::vector<Eigen::Vector2d> first_half;
  for (std::size_t i = 0; i < run.map_scans_end; ++i)
    if (run.has_pose[i] != 0) first_half.push_back(run.T_global_base[i].translation());
  std::vector<std::size_t> queries;
  const std::size_t start = std::max(run.first_half_end, options.window_scans);
  for (std::size_t i = start; i < run.T_global_base.size(); i += options.query_every) {
    if (run.has_pose[i] == 0) continue;
    const Eigen::Vector2d p = run.T_global_base[i].translation();
    const bool near = std::any_of(first_half.begin(), first_half.end(), [&](const Eigen::Vector2d& q) {
      return (p - q).norm() <= options.max_distance_to_map_m;
    });
    if (near) queries.push_back(i);
    if (options.max_queries > 0 && queries.size() >= options.max_queries) break;
  }
  return queries;
}

std::vector<QueryMapBuilder::Scan> QueryWindow(const carmen::CarmenLog& log, std::size_t scan,
                                               std::size_t window_scans) {
  std::vector<QueryMapBuilder::Scan> window;
  const std::size_t first = scan + 1 >= window_scans ? scan + 1 - window_scans : 0;
  for (std::size_t i = first; i <= scan; ++i)
    window.push_back({log.scans[i].scan, log.scans[i].odometry_pose});
  return window;
}

std::vector<QueryOutcome> RunQueries(const carmen::CarmenLog& log, const ReferenceRun& run,
                                     const std::vector<std::size_t>& queries, const Relocaliser& relocaliser,
                                     const QueryMapBuilder& builder, const RelocBenchOptions& options) {
  std::vector<QueryOutcome> outcomes;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    QueryOutcome outcome;
    outcome.scan = queries[q];
    const auto build_start = std::chrono::steady_clock::now();
    const QueryMap query = builder.Build(QueryWindow(log, outcome.scan, options.window_scans));
    outcome.build_ms = MsSince(build_start);
    // The window's last scan may have been dropped by the fresh front-end; then its pose is not the query's.
    const double cpu_start_ms = ThreadCpuMs();
    outcome.result = relocaliser.Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
    outcome.cpu_ms = ThreadCpuMs() - cpu_start_ms;
    const bool has_reference = run.has_pose[outcome.scan] != 0;
    const Pose2D& reference = run.T_global_base[outcome.scan];
    outcome.has_reference = has_reference;
    outcome.reference = reference;
    if (outcome.result.status == RelocalisationStatus::kAccepted && has_reference)
      Compare(outcome.result.T_global_sensor * options.T_base_sensor.inverse(), reference, &outcome.error_m,
              &outcome.error_deg);
    if (options.brute_force_every > 0 && q % options.brute_force_every == 0) {
      outcome.brute_force = relocaliser.RelocaliseBruteForce(query.points_sensor);
      if (outcome.brute_force->status == RelocalisationStatus::kAccepted && has_reference)
        Compare(outcome.brute_force->T_global_sensor * options.T_base_sensor.inverse(), reference,
                &outcome.brute_error_m, &outcome.brute_error_deg);
    }
    outcomes.push_back(std::move(outcome));
  }
  return outcomes;
}

}  // namespace wsdf
