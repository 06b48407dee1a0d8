#include "tools/offline/offline_runner.h"

#include <algorithm>
#include <chrono>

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

}  // namespace

OfflineRunner::OfflineRunner(const FrontEndOptions& options, std::size_t max_scans)
    : options_(options), max_scans_(max_scans) {}

void OfflineRunner::Run(const carmen::CarmenLog& log,
                        const std::function<void(std::size_t, std::size_t, const FrontEndResult&)>& on_scan) {
  FrontEnd front_end(options_);
  const std::size_t total = std::min(log.scans.size(), max_scans_);
  std::vector<double> latencies_ms;
  latencies_ms.reserve(total);
  for (std::size_t i = 0; i < total; ++i) {
    const carmen::CarmenScan& scan = log.scans[i];
    const auto start = std::chrono::steady_clock::now();
    const std::optional<FrontEndResult> result = front_end.AddScan(scan.scan, scan.odometry_pose);
    const auto stop = std::chrono::steady_clock::now();
    latencies_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    if (!result.has_value()) continue;  // out of order: counted by the front-end
    if (result->inserted) inserted_.push_back(trajectory_.size());
    trajectory_.push_back({scan.ipc_timestamp_s, result->T_map_base});
    on_scan(i + 1, total, *result);
  }
  report_.scans = total;
  if (total > 1)
    report_.data_duration_s = log.scans[total - 1].ipc_timestamp_s - log.scans[0].ipc_timestamp_s;
  for (const double ms : latencies_ms) report_.front_end_wall_s += ms * 1e-3;
  report_.latency_p50_ms = Percentile(latencies_ms, 0.50);
  report_.latency_p99_ms = Percentile(latencies_ms, 0.99);
  report_.latency_max_ms =
      latencies_ms.empty() ? 0.0 : *std::max_element(latencies_ms.begin(), latencies_ms.end());
  report_.map_bytes = front_end.MemoryBytes();
  report_.front_end = front_end.stats();
}

MapImage OfflineRunner::RenderMap(const carmen::CarmenLog& log) const {
  OccupancyGridOptions grid_options;
  grid_options.resolution_m = options_.kind == FrontEndKind::kHectorGn ? options_.hector_gn.map.resolution_m
                                                                       : options_.wsdf_lm.map.resolution_m;
  OccupancyGrid grid(grid_options);
  std::vector<Eigen::Vector2d> points_map;
  // trajectory_ skips out-of-order scans, so map trajectory indices back to log scans by stamp order.
  std::size_t log_index = 0;
  for (const std::size_t t : inserted_) {
    while (log_index < log.scans.size() && log.scans[log_index].ipc_timestamp_s != trajectory_[t].stamp_s)
      ++log_index;
    if (log_index == log.scans.size()) break;
    const FilteredScan filtered = FilterScan(log.scans[log_index].scan, options_.scan_filter);
    const Pose2D T_map_sensor = trajectory_[t].pose * options_.T_base_sensor;
    TransformPoints(filtered.points_sensor, T_map_sensor, &points_map);
    grid.Insert(points_map, T_map_sensor.translation());
  }
  return RenderMapImage(grid, MapImageOptions{});
}

}  // namespace wsdf
