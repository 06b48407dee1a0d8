#include "tools/offline/slam_offline_runner.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "core/front_end/scan_filter.h"
#include "core/map/occupancy_grid.h"
#include "core/matching/scan_to_map_matcher.h"

namespace wsdf {
namespace {

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
  return values[index];
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

SlamOfflineRunner::SlamOfflineRunner(const SlamSystemOptions& options, std::size_t max_scans)
    : options_(options), max_scans_(max_scans) {}

void SlamOfflineRunner::Run(
    const carmen::CarmenLog& log,
    const std::function<void(std::size_t, std::size_t, const FrontEndResult&)>& on_scan, SlamState* state) {
  SlamSystem slam(options_);
  const std::size_t total = std::min(log.scans.size(), max_scans_);
  std::vector<double> latencies_ms;
  latencies_ms.reserve(total);
  struct ScanRecord {
    double stamp_s;
    Pose2D T_local_base;
    std::optional<std::size_t> last_node;
  };
  std::vector<ScanRecord> records;
  std::optional<std::size_t> last_node;
  for (std::size_t i = 0; i < total; ++i) {
    const carmen::CarmenScan& scan = log.scans[i];
    const auto start = std::chrono::steady_clock::now();
    const std::optional<SlamScanResult> result = slam.AddScan(scan.scan, scan.odometry_pose);
    latencies_ms.push_back(SecondsSince(start) * 1e3);
    const auto back_end_start = std::chrono::steady_clock::now();
    slam.DoBackEndWork();
    slam_report_.back_end_wall_s += SecondsSince(back_end_start);
    if (!result.has_value()) continue;  // out of order: counted by the front-end
    if (result->node.has_value()) {
      last_node = result->node;
      node_log_index_.push_back(i);
    }
    records.push_back({scan.ipc_timestamp_s, result->front_end.T_map_base, last_node});
    on_scan(i + 1, total, result->front_end);
  }
  const auto finish_start = std::chrono::steady_clock::now();
  slam.Finish();
  slam_report_.back_end_wall_s += SecondsSince(finish_start);
  if (state != nullptr) *state = slam.ExportState();

  const SlamBackEnd& back_end = slam.back_end();
  for (const ScanRecord& record : records) {
    Pose2D pose = record.T_local_base;
    if (record.last_node.has_value()) {
      const std::size_t n = *record.last_node;
      pose = back_end.NodePose(n) * (back_end.NodeLocalPose(n).inverse() * record.T_local_base);
    }
    trajectory_.push_back({record.stamp_s, pose});
  }
  report_.scans = total;
  if (total > 1)
    report_.data_duration_s = log.scans[total - 1].ipc_timestamp_s - log.scans[0].ipc_timestamp_s;
  for (const double ms : latencies_ms) report_.front_end_wall_s += ms * 1e-3;
  report_.latency_p50_ms = Percentile(latencies_ms, 0.50);
  report_.latency_p99_ms = Percentile(latencies_ms, 0.99);
  report_.latency_max_ms =
      latencies_ms.empty() ? 0.0 : *std::max_element(latencies_ms.begin(), latencies_ms.end());
  report_.map_bytes = slam.front_end().MemoryBytes();
  for (const auto& submap : back_end.submaps())
    report_.map_bytes += submap->finished() ? submap->MemoryBytes() : 0;
  report_.front_end = slam.front_end().stats();
  slam_report_.back_end = back_end.stats();
  slam_report_.optimization_wall_s = back_end.stats().optimizer_solve_time_s;
  slam_report_.constraint_search_wall_s =
      std::max(0.0, slam_report_.back_end_wall_s - slam_report_.optimization_wall_s);
  node_poses_.clear();
  for (std::size_t n = 0; n < back_end.num_nodes(); ++n) node_poses_.push_back(back_end.NodePose(n));
}

MapImage SlamOfflineRunner::RenderMap(const carmen::CarmenLog& log) const {
  OccupancyGridOptions grid_options;
  const FrontEndOptions& fe = options_.front_end;
  grid_options.resolution_m =
      fe.kind == FrontEndKind::kHectorGn ? fe.hector_gn.map.resolution_m : fe.wsdf_lm.map.resolution_m;
  OccupancyGrid grid(grid_options);
  std::vector<Eigen::Vector2d> points_map;
  for (std::size_t n = 0; n < node_poses_.size(); ++n) {
    const FilteredScan filtered = FilterScan(log.scans[node_log_index_[n]].scan, fe.scan_filter);
    const Pose2D T_map_sensor = node_poses_[n] * fe.T_base_sensor;
    TransformPoints(filtered.points_sensor, T_map_sensor, &points_map);
    grid.Insert(points_map, T_map_sensor.translation());
  }
  return RenderMapImage(grid, MapImageOptions{});
}

nlohmann::json SlamOfflineRunner::SummaryJson() const {
  const SlamBackEndStats& s = slam_report_.back_end;
  return {{"nodes", s.nodes},
          {"submaps", s.submaps},
          {"loop_closures",
           {{"tried", s.loop_closures_tried},
            {"accepted", s.loop_closures_accepted},
            {"rejected", s.loop_closures_rejected},
            {"disabled", s.loop_closures_disabled},
            {"candidates_skipped", s.candidates_skipped}}},
          {"optimizations", s.optimizations},
          {"optimizer_iterations", s.optimizer_iterations},
          {"back_end_wall_s", slam_report_.back_end_wall_s},
          {"optimization_wall_s", slam_report_.optimization_wall_s},
          {"constraint_search_wall_s", slam_report_.constraint_search_wall_s},
          {"total_real_time_factor",
           slam_report_.total_real_time_factor(report_.data_duration_s, report_.front_end_wall_s)}};
}

}  // namespace wsdf
