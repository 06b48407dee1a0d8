#include "tools/offline/slam_offline_runner.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <exception>
#include <optional>
#include <thread>

#include "core/front_end/scan_filter.h"
#include "core/map/occupancy_grid.h"
#include "core/matching/scan_to_map_matcher.h"
#include "daemon/runtime/bounded_queue.h"
#include "daemon/runtime/worker_pool.h"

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

SlamOfflineRunner::SlamOfflineRunner(const SlamSystemOptions& options, std::size_t max_scans, int threads)
    : options_(options), max_scans_(max_scans), threads_(threads) {
  assert(threads >= 1);
}

void SlamOfflineRunner::Run(
    const carmen::CarmenLog& log,
    const std::function<void(std::size_t, std::size_t, const FrontEndResult&)>& on_scan, SlamState* state) {
  const auto run_start = std::chrono::steady_clock::now();
  FrontEnd front_end(SlamSystem::WithSubmaps(options_));
  SlamBackEnd back_end(options_.back_end);
  back_end.SetLoopClosureProposer(proposer_);
  std::optional<runtime::WorkerPool> pool;
  if (threads_ > 1) {
    pool.emplace(threads_);
    back_end.SetParallelFor(pool->AsParallelFor());
  }
  const std::size_t total = std::min(log.scans.size(), max_scans_);
  // The back-end's thread (threads > 1) takes the nodes in order, as many as are queued at a time. Room
  // for every scan: nothing is ever refused (offline, every node counts).
  runtime::BoundedQueue<SlamNode> nodes_queue(threads_ > 1 ? total + 1 : 0,
                                              runtime::DropPolicy::kRejectNewest);
  std::exception_ptr back_end_error;
  const auto back_end_loop = [&] {
    try {
      SlamNode node;
      while (true) {
        if (!nodes_queue.PopFor(&node, std::chrono::seconds(1))) {
          if (nodes_queue.closed() && nodes_queue.size() == 0) break;
          continue;  // a timeout: the front-end is still running
        }
        const auto start = std::chrono::steady_clock::now();
        back_end.AddNode(std::move(node));
        while (nodes_queue.TryPop(&node)) back_end.AddNode(std::move(node));
        back_end.ProcessQueue();
        slam_report_.back_end_wall_s += SecondsSince(start);
      }
      const auto start = std::chrono::steady_clock::now();
      back_end.Finish();
      slam_report_.back_end_wall_s += SecondsSince(start);
    } catch (...) {
      back_end_error = std::current_exception();
    }
  };
  std::thread back_end_thread;
  if (threads_ > 1) back_end_thread = std::thread(back_end_loop);

  std::vector<double> latencies_ms;
  latencies_ms.reserve(total);
  struct ScanRecord {
    double stamp_s;
    Pose2D T_local_base;
    std::optional<std::size_t> last_node;
  };
  std::vector<ScanRecord> records;
  std::optional<std::size_t> last_node;
  std::size_t nodes = 0;
  // The back-end thread must be joined however the loop below ends.
  struct JoinOnExit {
    runtime::BoundedQueue<SlamNode>& queue;
    std::thread& thread;
    ~JoinOnExit() {
      queue.Close();
      if (thread.joinable()) thread.join();
    }
  } join_on_exit{nodes_queue, back_end_thread};
  for (std::size_t i = 0; i < total; ++i) {
    const carmen::CarmenScan& scan = log.scans[i];
    const auto start = std::chrono::steady_clock::now();
    const std::optional<FrontEndResult> result = front_end.AddScan(scan.scan, scan.odometry_pose);
    latencies_ms.push_back(SecondsSince(start) * 1e3);
    if (result.has_value() && result->inserted) {
      SlamNode node = SlamSystem::MakeNode(scan.scan, scan.odometry_pose, *result, front_end.options());
      if (threads_ > 1) {
        [[maybe_unused]] const bool queued = nodes_queue.Push(std::move(node));
        assert(queued);
      } else {
        const auto back_end_start = std::chrono::steady_clock::now();
        back_end.AddNode(std::move(node));
        back_end.ProcessQueue();
        slam_report_.back_end_wall_s += SecondsSince(back_end_start);
      }
      last_node = nodes++;
      node_log_index_.push_back(i);
    }
    if (!result.has_value()) continue;  // out of order: counted by the front-end
    records.push_back({scan.ipc_timestamp_s, result->T_map_base, last_node});
    on_scan(i + 1, total, *result);
  }
  nodes_queue.Close();
  if (threads_ > 1)
    back_end_thread.join();
  else
    back_end_loop();  // nothing queued: just the final optimisation (pushes never happen at one thread)
  if (back_end_error) std::rethrow_exception(back_end_error);
  slam_report_.run_wall_s = SecondsSince(run_start);
  slam_report_.threads = threads_;
  if (state != nullptr) {
    state->front_end = front_end.options();
    back_end.ExportState(state);
  }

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
  report_.map_bytes = front_end.MemoryBytes();
  for (const auto& submap : back_end.submaps())
    report_.map_bytes += submap->finished() ? submap->MemoryBytes() : 0;
  report_.front_end = front_end.stats();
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
            {"candidates_skipped", s.candidates_skipped},
            {"tracked_searches", s.tracked_searches},
            {"appearance_queries", s.appearance_queries},
            {"appearance_proposals", s.appearance_proposals},
            {"appearance_accepted", s.appearance_closures}}},
          {"optimizations", s.optimizations},
          {"optimizer_iterations", s.optimizer_iterations},
          {"back_end_wall_s", slam_report_.back_end_wall_s},
          {"optimization_wall_s", slam_report_.optimization_wall_s},
          {"constraint_search_wall_s", slam_report_.constraint_search_wall_s},
          {"run_wall_s", slam_report_.run_wall_s},
          {"threads", slam_report_.threads},
          {"total_real_time_factor", slam_report_.total_real_time_factor(report_.data_duration_s)}};
}

}  // namespace wsdf
