#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Core>

#include "core/laser_scan.h"
#include "core/pose2d.h"
#include "core/scan_filter.h"
#include "core/sensor_time.h"
#include "core/stamped_pose2d.h"
#include "daemon/runtime/bounded_queue.h"
#include "daemon/server/daemon_service.h"

namespace wsdf::runtime {

/// One front-end result handed to the back-end: every scan's pose, and the scan itself when the
/// front-end inserted it into its map.
struct BackEndScan {
  SensorTime stamp{};
  Pose2D T_map_base;  ///< In the front-end's map frame.
  bool inserted = false;
  LaserScan scan;  ///< Base frame; empty unless `inserted`.
};

/// Options of BackEndWorker.
struct BackEndWorkerOptions {
  /// Scans queued from the front-end; full: the oldest is dropped (the front-end never waits).
  std::size_t queue_capacity = 256;
  /// How the kept scans are turned into points for the saved map.
  ScanFilterOptions scan_filter;
  /// Map resolution of the saved occupancy picture, metres.
  double map_resolution_m = 0.05;
  /// Where maps go (the state directory only).
  std::filesystem::path state_directory;
};

/// Counters of BackEndWorker; readable from any thread.
struct BackEndStats {
  std::atomic<std::uint64_t> poses{0};       ///< Trajectory poses kept.
  std::atomic<std::uint64_t> scans_kept{0};  ///< Inserted scans kept for the map.
  std::atomic<std::uint64_t> maps_saved{0};
  std::atomic<std::uint64_t> save_failures{0};
  std::atomic<double> last_save_ms{0.0};
};

/// The back-end thread. Today it keeps what saving a map needs — the trajectory and the scans the front-end
/// inserted, as points in the base frame — and writes map PGM + YAML + PNG and the TUM trajectory atomically
/// into the state directory on request and at shutdown. THE SEAM for the SLAM back-end (pose graph, loop
/// closure): Consume() is where each scan arrives on this thread, and SaveMapFiles() renders from the poses
/// it holds; an optimiser replaces the poses here and publishes the map correction T_map_odom back.
class BackEndWorker {
 public:
  explicit BackEndWorker(const BackEndWorkerOptions& options);
  ~BackEndWorker();
  BackEndWorker(const BackEndWorker&) = delete;
  BackEndWorker& operator=(const BackEndWorker&) = delete;

  void Start();
  /// Queues a scan from the front-end (never blocks; see BackEndWorkerOptions::queue_capacity).
  void Submit(BackEndScan&& scan) { scans_.Push(std::move(scan)); }
  /// Queues a map save under `name` (validated by the caller) with the map frame re-anchored by
  /// `T_user_map` (set_pose); `done` is called from the worker thread. Refused (done called at once with an
  /// error) when the command queue is full or the worker stopped.
  void RequestSave(const std::string& name, const Pose2D& T_user_map, daemon::ReplyCallback done);
  /// Closes the queue, processes what is queued, runs the pending saves, and joins the thread.
  void StopAndDrain();

  const QueueCounters& queue_counters() const { return scans_.counters(); }
  const BackEndStats& stats() const { return stats_; }

  /// Writes `<dir>/<name>.pgm/.yaml/.png` and `<name>.tum` from the poses and scans given. Pure I/O helper.
  static daemon::ServiceReply SaveMapFiles(
      const std::filesystem::path& directory, const std::string& name,
      const std::vector<StampedPose2D>& trajectory,
      const std::vector<std::pair<Pose2D, std::vector<Eigen::Vector2d>>>& scans, double resolution_m);

 private:
  struct SaveRequest {
    std::string name;
    Pose2D T_user_map;
    daemon::ReplyCallback done;
  };

  void Run();
  void Consume(BackEndScan&& scan);
  void Save(const SaveRequest& request);

  BackEndWorkerOptions options_;
  BoundedQueue<BackEndScan> scans_;
  BoundedQueue<SaveRequest> saves_;
  std::thread thread_;
  // Owned by the worker thread.
  std::vector<StampedPose2D> trajectory_;
  std::vector<std::pair<Pose2D, std::vector<Eigen::Vector2d>>> kept_scans_;  // T_map_base, points (base)
  BackEndStats stats_;
};

}  // namespace wsdf::runtime
