#include "daemon/runtime/localisation_mode.h"

#include <utility>

#include "daemon/state/slam_state_file.h"

namespace wsdf::runtime {
namespace {

void AddStats(const LocaliserStats& s, LocaliserStats* sum) {
  sum->scans += s.scans;
  sum->tracked += s.tracked;
  sum->lost_episodes += s.lost_episodes;
  sum->relocalisation_searches += s.relocalisation_searches;
  sum->relocalisations += s.relocalisations;
  sum->relocalisations_dropped += s.relocalisations_dropped;
}

}  // namespace

std::unique_ptr<LocalisationMode> LocalisationMode::Load(const std::filesystem::path& file,
                                                         const FrontEndOptions& configured,
                                                         const LocaliserOptions& options,
                                                         std::string* error) {
  if (const std::string invalid = options.Validate(); !invalid.empty()) {
    *error = "localiser options: " + invalid;
    return nullptr;
  }
  SlamState map;
  if (!LoadSlamStateFile(file, configured, &map, error)) return nullptr;
  if (map.submaps.empty()) {
    *error = file.string() + ": the saved map has no submap to localise against";
    return nullptr;
  }
  return std::make_unique<LocalisationMode>(std::move(map), options);
}

LocalisationMode::LocalisationMode(SlamState map, const LocaliserOptions& options)
    : map_(std::move(map)), options_(options), localiser_(std::make_unique<Localiser>(map_, options_)) {}

LocalisedPose LocalisationMode::AddScan(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base) {
  ApplyRequests();
  LocalisedPose out;
  out.result = localiser_->AddScan(scan, T_odom_base);
  out.state = StateFor(out.result);
  std::lock_guard lock(mutex_);
  stats_ = localiser_->stats();
  status_ = std::string(ToString(out.result.status));
  if (out.state == daemon::TrackingState::kRelocalised) ++relocalised_;
  return out;
}

void LocalisationMode::ApplyRequests() {
  bool relocalise = false, set_pose = false;
  Pose2D T_map_base;
  {
    std::lock_guard lock(mutex_);
    std::swap(relocalise, relocalise_pending_);
    std::swap(set_pose, set_pose_pending_);
    T_map_base = pending_T_map_base_;
    if (relocalise) {
      AddStats(localiser_->stats(), &stats_done_);
      stats_ = LocaliserStats{};
    }
  }
  if (relocalise) {
    // A fresh Localiser over the same (immutable, shared) submaps: no pose, so it searches the whole map.
    localiser_ = std::make_unique<Localiser>(map_, options_);
    tracked_since_found_ = false;
  }
  if (set_pose) {
    localiser_->set_pose(T_map_base);
    tracked_since_found_ = false;
  }
}

daemon::TrackingState LocalisationMode::StateFor(const LocalisationResult& result) {
  switch (result.status) {
    case LocalisationStatus::kUninitialised:
      return daemon::TrackingState::kInitialising;
    case LocalisationStatus::kLost:
      tracked_since_found_ = false;
      return daemon::TrackingState::kLost;
    case LocalisationStatus::kTracking:
      break;
  }
  if (tracked_since_found_) return daemon::TrackingState::kTracking;
  tracked_since_found_ = true;
  return daemon::TrackingState::kRelocalised;
}

void LocalisationMode::RequestSetPose(const Pose2D& T_map_base) {
  std::lock_guard lock(mutex_);
  set_pose_pending_ = true;
  pending_T_map_base_ = T_map_base;
  ++set_pose_requests_;
}

void LocalisationMode::RequestRelocalise() {
  std::lock_guard lock(mutex_);
  relocalise_pending_ = true;
  set_pose_pending_ = false;  // The search replaces a prior given before it.
  ++relocalise_requests_;
}

nlohmann::json LocalisationMode::StatusJson() const {
  std::lock_guard lock(mutex_);
  LocaliserStats total = stats_done_;
  AddStats(stats_, &total);
  return {{"localiser_status", status_},
          {"map_submaps", map_.submaps.size()},
          {"map_nodes", map_.nodes.size()},
          {"scans", total.scans},
          {"tracked", total.tracked},
          {"lost_episodes", total.lost_episodes},
          {"relocalisation_searches", total.relocalisation_searches},
          {"relocalisations_confirmed", total.relocalisations},
          {"relocalisations_dropped", total.relocalisations_dropped},
          {"found", relocalised_},
          {"set_pose_requests", set_pose_requests_},
          {"relocalise_requests", relocalise_requests_}};
}

}  // namespace wsdf::runtime
