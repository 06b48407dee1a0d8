#include "daemon/runtime/localisation_mode.h"

#include <utility>

#include "daemon/files/vocabulary_file.h"
#include "daemon/state/slam_state_file.h"

namespace wsdf::runtime {
namespace {

std::unique_ptr<Localiser> MakeLocaliser(const SlamState& map, const LocalisationConfig& options,
                                         std::shared_ptr<const Vocabulary> vocabulary,
                                         BowRelocalisationCandidateSource** bow) {
  std::unique_ptr<RelocalisationCandidateSource> candidates;
  if (vocabulary) {
    auto source =
        std::make_unique<BowRelocalisationCandidateSource>(map, std::move(vocabulary), options.appearance);
    *bow = source.get();
    candidates = std::move(source);
  }
  return std::make_unique<Localiser>(map, options.localiser, std::move(candidates));
}

}  // namespace

std::unique_ptr<LocalisationMode> LocalisationMode::Load(const std::filesystem::path& file,
                                                         const FrontEndOptions& configured,
                                                         const LocalisationConfig& options,
                                                         const std::filesystem::path& vocabulary_file,
                                                         std::string* error) {
  if (const std::string invalid = options.localiser.Validate(); !invalid.empty()) {
    *error = "localiser options: " + invalid;
    return nullptr;
  }
  if (const std::string invalid = options.appearance.Validate(); !invalid.empty()) {
    *error = "relocalisation by appearance options: " + invalid;
    return nullptr;
  }
  std::shared_ptr<const Vocabulary> vocabulary;
  if (!vocabulary_file.empty() && !(vocabulary = LoadVocabularyFile(vocabulary_file, error))) {
    *error = "relocalisation vocabulary: " + *error;
    return nullptr;
  }
  SlamState map;
  if (!LoadSlamStateFile(file, configured, &map, error)) return nullptr;
  if (map.submaps.empty()) {
    *error = file.string() + ": the saved map has no submap to localise against";
    return nullptr;
  }
  return std::make_unique<LocalisationMode>(std::move(map), options, std::move(vocabulary));
}

LocalisationMode::LocalisationMode(SlamState map, const LocalisationConfig& options,
                                   std::shared_ptr<const Vocabulary> vocabulary)
    : map_(std::move(map)), options_(options) {
  localiser_ = MakeLocaliser(map_, options_, std::move(vocabulary), &bow_);
}

std::string LocalisationMode::RelocalisationDescription() const {
  if (!bow_) return "relocalisation by branch and bound over the submaps (no vocabulary)";
  std::string text = "relocalisation by appearance (bag of words over " +
                     std::to_string(map_.submaps.size()) + " submaps, " +
                     std::to_string(bow_->submaps_from_map()) +
                     " of them as described in the map; database built in " +
                     std::to_string(static_cast<int>(bow_->database_build_ms())) + " ms)";
  if (!bow_->why_described().empty()) text += "; described afresh: " + bow_->why_described();
  return text;
}

LocalisedPose LocalisationMode::AddScan(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base) {
  ApplyRequests();
  LocalisedPose out;
  out.result = localiser_->AddScan(scan, T_odom_base);
  out.state = StateFor(out.result);
  std::lock_guard lock(mutex_);
  stats_ = localiser_->stats();
  if (bow_) bow_queries_ = bow_->queries();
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
  }
  if (relocalise) {
    // No pose: the next scans search the whole map; the grids and the database are kept.
    localiser_->Forget();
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
  const LocaliserStats& total = stats_;
  return {{"localiser_status", status_},
          {"relocalisation", bow_ ? "bag_of_words" : "branch_and_bound"},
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
          {"relocalise_requests", relocalise_requests_},
          {"bow_queries", bow_queries_},
          {"bow_database_build_ms", bow_ ? bow_->database_build_ms() : 0.0},
          {"bow_submaps_from_map", bow_ ? bow_->submaps_from_map() : 0}};
}

}  // namespace wsdf::runtime
