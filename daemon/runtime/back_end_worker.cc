#include "daemon/runtime/back_end_worker.h"

#include <chrono>
#include <system_error>
#include <utility>

#include "core/map_image.h"
#include "core/occupancy_grid.h"
#include "core/scan_to_map_matcher.h"
#include "daemon/files/tum_trajectory_file.h"
#include "daemon/map_writer.h"

namespace wsdf::runtime {
namespace {

constexpr std::size_t kSaveQueueCapacity = 8;

}  // namespace

BackEndWorker::BackEndWorker(const BackEndWorkerOptions& options)
    : options_(options),
      scans_(options.queue_capacity, DropPolicy::kDropOldest),
      saves_(kSaveQueueCapacity, DropPolicy::kRejectNewest) {}

BackEndWorker::~BackEndWorker() { StopAndDrain(); }

void BackEndWorker::Start() {
  thread_ = std::thread([this] { Run(); });
}

void BackEndWorker::RequestSave(const std::string& name, const Pose2D& T_user_map,
                                daemon::ReplyCallback done) {
  SaveRequest request{name, T_user_map, done};
  if (!saves_.Push(std::move(request))) {
    done(daemon::ServiceReply{false, "save_map refused: the back-end is busy or stopping", {}});
  }
}

void BackEndWorker::StopAndDrain() {
  scans_.Close();
  saves_.Close();
  if (thread_.joinable()) thread_.join();
}

void BackEndWorker::Run() {
  BackEndScan scan;
  SaveRequest save;
  for (;;) {
    const bool got_scan = scans_.PopFor(&scan, std::chrono::milliseconds(50));
    if (got_scan) Consume(std::move(scan));
    // Saves see every scan queued before them: drain the scans first.
    while (scans_.TryPop(&scan)) Consume(std::move(scan));
    while (saves_.TryPop(&save)) Save(save);
    if (!got_scan && scans_.closed() && saves_.closed() && scans_.size() == 0 && saves_.size() == 0) return;
  }
}

void BackEndWorker::Consume(BackEndScan&& scan) {
  trajectory_.push_back({ToSeconds(scan.stamp), scan.T_map_base});
  stats_.poses.fetch_add(1, std::memory_order_relaxed);
  if (!scan.inserted) return;
  FilteredScan filtered = FilterScan(scan.scan, options_.scan_filter);
  kept_scans_.emplace_back(scan.T_map_base, std::move(filtered.points_sensor));
  stats_.scans_kept.fetch_add(1, std::memory_order_relaxed);
}

void BackEndWorker::Save(const SaveRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<StampedPose2D> trajectory = trajectory_;
  for (StampedPose2D& pose : trajectory) pose.pose = request.T_user_map * pose.pose;
  std::vector<std::pair<Pose2D, std::vector<Eigen::Vector2d>>> scans;
  scans.reserve(kept_scans_.size());
  for (const auto& [T_map_base, points] : kept_scans_)
    scans.emplace_back(request.T_user_map * T_map_base, points);
  daemon::ServiceReply reply =
      SaveMapFiles(options_.state_directory, request.name, trajectory, scans, options_.map_resolution_m);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  stats_.last_save_ms.store(ms);
  (reply.ok ? stats_.maps_saved : stats_.save_failures).fetch_add(1);
  if (reply.ok) reply.details["save_ms"] = ms;
  request.done(std::move(reply));
}

daemon::ServiceReply BackEndWorker::SaveMapFiles(
    const std::filesystem::path& directory, const std::string& name,
    const std::vector<StampedPose2D>& trajectory,
    const std::vector<std::pair<Pose2D, std::vector<Eigen::Vector2d>>>& scans, double resolution_m) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) return {false, "cannot create the state directory " + directory.string() + ": " + ec.message(), {}};
  OccupancyGridOptions grid_options;
  grid_options.resolution_m = resolution_m;
  OccupancyGrid grid(grid_options);
  std::vector<Eigen::Vector2d> points_map;
  for (const auto& [T_map_base, points_base] : scans) {
    TransformPoints(points_base, T_map_base, &points_map);
    grid.Insert(points_map, T_map_base.translation());
  }
  std::vector<Pose2D> path;
  path.reserve(trajectory.size());
  for (const StampedPose2D& pose : trajectory) path.push_back(pose.pose);
  std::string error;
  const std::filesystem::path prefix = directory / name;
  if (!WriteMapFiles(RenderMapImage(grid, MapImageOptions{}), path, prefix.string(), &error))
    return {false, "map not saved: " + error, {}};
  const std::filesystem::path tum = directory / (name + ".tum");
  if (!WriteTumTrajectory(tum, trajectory, &error)) return {false, "trajectory not saved: " + error, {}};
  nlohmann::json details;
  details["files"] = {name + ".pgm", name + ".yaml", name + ".png", name + ".tum"};
  details["poses"] = trajectory.size();
  details["scans"] = scans.size();
  return {true, "", details};
}

}  // namespace wsdf::runtime
