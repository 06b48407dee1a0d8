#include "daemon/runtime/back_end_worker.h"

#include <algorithm>
#include <chrono>
#include <system_error>
#include <utility>

#include "core/front_end/front_end.h"
#include "core/localisation/saved_submap_appearance.h"
#include "core/map/occupancy_grid.h"
#include "core/matching/scan_to_map_matcher.h"
#include "core/submaps/composite_map_image.h"
#include "core/submaps/submap.h"
#include "daemon/files/tum_trajectory_file.h"
#include "daemon/map_writer.h"
#include "daemon/runtime/realtime_setup.h"
#include "daemon/state/slam_state_file.h"

namespace wsdf::runtime {
namespace {

constexpr std::size_t kSaveQueueCapacity = 8;

SlamBackEndOptions WithoutNodePoints(SlamBackEndOptions options) {
  options.release_node_points = true;  // The worker keeps what the saved map needs itself.
  return options;
}

void StoreMax(std::atomic<double>* target, double value) {
  double current = target->load(std::memory_order_relaxed);
  while (value > current && !target->compare_exchange_weak(current, value)) {
  }
}

}  // namespace

BackEndWorker::BackEndWorker(const BackEndWorkerOptions& options)
    : options_(options),
      scans_(options.queue_capacity, DropPolicy::kDropOldest),
      saves_(kSaveQueueCapacity, DropPolicy::kRejectNewest),
      slam_(WithoutNodePoints(options.slam)) {}

BackEndWorker::~BackEndWorker() { StopAndDrain(); }

void BackEndWorker::Start() {
  thread_ = std::thread([this] { Run(); });
}

Pose2D BackEndWorker::T_global_local() const {
  std::lock_guard lock(correction_mutex_);
  return T_global_local_;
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
  // Status shows the nice value in effect (0 when it could not be set; the worker runs on regardless).
  if (options_.nice > 0 && LowerCurrentThreadPriority(options_.nice).empty())
    stats_.nice.store(options_.nice);
  if (options_.search_threads > 1) {
    search_pool_ = std::make_unique<WorkerPool>(options_.search_threads, options_.nice);
    slam_.SetParallelFor(search_pool_->AsParallelFor());
  }
  BackEndScan scan;
  SaveRequest save;
  for (;;) {
    const bool got_scan = scans_.PopFor(&scan, std::chrono::milliseconds(50));
    if (got_scan) Consume(std::move(scan));
    // Saves see every scan queued before them: drain the scans first.
    while (scans_.TryPop(&scan)) Consume(std::move(scan));
    if (scans_.closed() && scans_.size() == 0 && !finished_) Finish();
    while (saves_.TryPop(&save)) {
      // The final save is queued after the scans were closed, possibly after the check above in this same
      // pass: it must still see every scan and the finished state (all submaps, the final optimisation).
      while (scans_.TryPop(&scan)) Consume(std::move(scan));
      if (scans_.closed() && scans_.size() == 0 && !finished_) Finish();
      Save(save);
    }
    if (!got_scan && scans_.closed() && saves_.closed() && scans_.size() == 0 && saves_.size() == 0) return;
  }
}

void BackEndWorker::Consume(BackEndScan&& scan) {
  const auto start = std::chrono::steady_clock::now();
  if (scan.inserted) {
    SlamNode& node = scan.node;
    const std::size_t index = slam_.num_nodes();
    if (!node.submaps.empty()) {
      recent_scans_.push_back({index, node.submaps.front()->id(), node.submaps.back()->id(),
                               node.points_sensor, std::move(node.ranges_m), node.T_base_sensor});
    }
    if (node.finished) {
      // Submaps finish in id order: the scans whose newest submap this is (or an older one) are held by
      // finished submaps alone now.
      finished_submaps_.push_back(node.finished);
      const int finished_id = node.finished->id();
      while (!recent_scans_.empty() && recent_scans_.front().last_submap_id <= finished_id)
        recent_scans_.pop_front();
    }
    slam_.AddNode(std::move(node));
    // Behind (more than half the queue waiting) or shutting down: keep adding nodes and optimising, skip
    // the loop-closure searches (counted) so that the queue drains and the final save stays bounded.
    slam_.SetLoopClosureSearch(!scans_.closed() && 2 * scans_.size() <= options_.queue_capacity);
    slam_.ProcessQueue();
    last_node_ = index;
    {
      std::lock_guard lock(correction_mutex_);
      T_global_local_ = slam_.T_global_local();
    }
  }
  records_.push_back({ToSeconds(scan.stamp), scan.T_local_base, last_node_});
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  stats_.work_ms_last.store(ms, std::memory_order_relaxed);
  StoreMax(&stats_.work_ms_max, ms);
  PublishCounters();
}

void BackEndWorker::Finish() {
  finished_ = true;
  slam_.Finish();
  {
    std::lock_guard lock(correction_mutex_);
    T_global_local_ = slam_.T_global_local();
  }
  stats_.finished.store(true);
  PublishCounters();
}

void BackEndWorker::PublishCounters() {
  const SlamBackEndStats& s = slam_.stats();
  stats_.poses.store(records_.size(), std::memory_order_relaxed);
  stats_.nodes.store(s.nodes, std::memory_order_relaxed);
  stats_.submaps.store(s.submaps, std::memory_order_relaxed);
  stats_.finished_submaps.store(finished_submaps_.size(), std::memory_order_relaxed);
  stats_.recent_scans_kept.store(recent_scans_.size(), std::memory_order_relaxed);
  stats_.loop_closures_tried.store(s.loop_closures_tried, std::memory_order_relaxed);
  stats_.loop_closures_accepted.store(s.loop_closures_accepted, std::memory_order_relaxed);
  stats_.loop_closures_rejected.store(s.loop_closures_rejected, std::memory_order_relaxed);
  stats_.appearance_queries.store(s.appearance_queries, std::memory_order_relaxed);
  stats_.appearance_proposals.store(s.appearance_proposals, std::memory_order_relaxed);
  stats_.appearance_closures.store(s.appearance_closures, std::memory_order_relaxed);
  stats_.optimizations.store(s.optimizations, std::memory_order_relaxed);
  stats_.searches_skipped.store(s.searches_skipped, std::memory_order_relaxed);
  stats_.optimization_s_total.store(s.optimizer_solve_time_s, std::memory_order_relaxed);
}

std::vector<StampedPose2D> BackEndWorker::OptimisedTrajectory(const Pose2D& T_user_map) const {
  std::vector<StampedPose2D> trajectory;
  trajectory.reserve(records_.size());
  for (const PoseRecord& record : records_) {
    Pose2D pose = slam_.T_global_local() * record.T_local_base;
    if (record.last_node.has_value()) {
      const std::size_t n = *record.last_node;
      pose = slam_.NodePose(n) * (slam_.NodeLocalPose(n).inverse() * record.T_local_base);
    }
    trajectory.push_back({record.stamp_s, T_user_map * pose});
  }
  return trajectory;
}

MapImage BackEndWorker::RenderMap(const Pose2D& T_user_map) const {
  std::vector<PlacedGrid> grids;
  grids.reserve(finished_submaps_.size() + 1);
  for (const std::shared_ptr<const Submap>& submap : finished_submaps_)
    grids.push_back({&submap->grid(), T_user_map * slam_.T_global_grid(*submap)});
  // The scans no finished submap holds yet, at their nodes' optimised poses.
  OccupancyGridOptions grid_options;
  grid_options.resolution_m = options_.map_resolution_m;
  OccupancyGrid recent(grid_options);
  std::vector<Eigen::Vector2d> points_map;
  for (const RecentScan& scan : recent_scans_) {
    if (scan.first_submap_id <= last_finished_id()) continue;
    const Pose2D T_map_sensor = T_user_map * slam_.NodePose(scan.node) * scan.T_base_sensor;
    TransformPoints(scan.points_sensor, T_map_sensor, &points_map);
    recent.Insert(points_map, T_map_sensor.translation());
  }
  grids.push_back({&recent, Pose2D()});
  return RenderCompositeMapImage(grids, options_.map_resolution_m, MapImageOptions{});
}

void BackEndWorker::Save(const SaveRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  daemon::ServiceReply reply =
      SaveMapFiles(options_.state_directory, request.name, OptimisedTrajectory(request.T_user_map),
                   RenderMap(request.T_user_map));
  if (reply.ok && options_.save_state) SaveState(request, &reply);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  stats_.last_save_ms.store(ms);
  (reply.ok ? stats_.maps_saved : stats_.save_failures).fetch_add(1);
  if (reply.ok) {
    reply.details["save_ms"] = ms;
    reply.details["submaps"] = finished_submaps_.size();
    reply.details["recent_scans"] = recent_scans_.size();
    reply.details["loop_closures"] = slam_.stats().loop_closures_accepted;
  }
  request.done(std::move(reply));
}

SlamState BackEndWorker::ExportState(const Pose2D& T_user_map) const {
  SlamState state;
  state.front_end = front_end_options_;
  slam_.ExportState(&state);
  for (SlamStateSubmap& submap : state.submaps) submap.T_global_submap = T_user_map * submap.T_global_submap;
  for (SlamStateNode& node : state.nodes) node.T_global_base = T_user_map * node.T_global_base;
  state.T_global_local = T_user_map * state.T_global_local;
  if (finished_) return state;
  // Submaps finish in id order: ids 0 .. finished_submaps_.size()-1 are frozen, the rest are active.
  for (std::size_t i = finished_submaps_.size(); i < state.submaps.size(); ++i)
    state.submaps[i].submap = RebuildActiveSubmap(*state.submaps[i].submap);
  return state;
}

std::shared_ptr<const Submap> BackEndWorker::RebuildActiveSubmap(const Submap& live) const {
  // Only the id and the origin of `live` are read: both are set when it is made and never written again,
  // while the front-end thread goes on inserting into its cells.
  const int id = live.id();
  auto copy = std::make_shared<Submap>(id, live.T_local_submap(), FrontEnd::MakeMatcher(front_end_options_),
                                       front_end_options_.submaps.grid);
  for (const RecentScan& scan : recent_scans_)
    if (scan.first_submap_id <= id && id <= scan.last_submap_id)
      copy->Insert(scan.points_sensor, scan.ranges_m, slam_.NodeLocalPose(scan.node) * scan.T_base_sensor);
  copy->Finish();
  return copy;
}

void BackEndWorker::SetDescriptionVocabulary(std::shared_ptr<const Vocabulary> vocabulary,
                                             const RelocaliserOptions& options) {
  describer_ = std::make_unique<Relocaliser>(std::move(vocabulary), options);
}

void BackEndWorker::SaveState(const SaveRequest& request, daemon::ServiceReply* reply) {
  SlamState state = ExportState(request.T_user_map);
  if (state.submaps.empty()) return;  // Nothing to localise against yet: no state file (and no field).
  if (describer_) {
    // Finished submaps are immutable and in id order, so a description made at an earlier save still
    // holds; a copy of an active one is described afresh at every save (it grows until it finishes).
    const std::size_t frozen = finished_ ? state.submaps.size() : finished_submaps_.size();
    for (std::size_t i = 0; i < state.submaps.size(); ++i) {
      if (i >= frozen) {
        state.submaps[i].description = ToDescription(describer_->Describe(*state.submaps[i].submap));
        continue;
      }
      if (i == descriptions_.size())
        descriptions_.push_back(ToDescription(describer_->Describe(*state.submaps[i].submap)));
      state.submaps[i].description = descriptions_[i];
    }
    state.vocabulary_id = describer_->vocabulary_id();
    state.features_id = describer_->features_id();
    reply->details["state_vocabulary"] = state.vocabulary_id;
  }
  const std::string file = request.name + ".wsdfstate";
  std::string error;
  if (!SaveSlamStateFile(options_.state_directory / file, state, &error)) {
    *reply = daemon::ServiceReply{false, "state not saved: " + error, {}};
    return;
  }
  reply->details["files"].push_back(file);
  reply->details["state_file"] = file;
  reply->details["state_submaps"] = state.submaps.size();
  reply->details["state_nodes"] = state.nodes.size();
}

daemon::ServiceReply BackEndWorker::SaveMapFiles(const std::filesystem::path& directory,
                                                 const std::string& name,
                                                 const std::vector<StampedPose2D>& trajectory,
                                                 const MapImage& map) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) return {false, "cannot create the state directory " + directory.string() + ": " + ec.message(), {}};
  std::vector<Pose2D> path;
  path.reserve(trajectory.size());
  for (const StampedPose2D& pose : trajectory) path.push_back(pose.pose);
  std::string error;
  const std::filesystem::path prefix = directory / name;
  if (!WriteMapFiles(map, path, prefix.string(), &error)) return {false, "map not saved: " + error, {}};
  const std::filesystem::path tum = directory / (name + ".tum");
  if (!WriteTumTrajectory(tum, trajectory, &error)) return {false, "trajectory not saved: " + error, {}};
  nlohmann::json details;
  details["files"] = {name + ".pgm", name + ".yaml", name + ".png", name + ".tum"};
  details["poses"] = trajectory.size();
  return {true, "", details};
}

}  // namespace wsdf::runtime
