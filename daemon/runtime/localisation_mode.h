#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "core/front_end/front_end.h"
#include "core/localisation/bow_relocalisation_candidate_source.h"
#include "core/localisation/localiser.h"
#include "core/relocalisation/vocabulary.h"
#include "core/slam/slam_state.h"
#include "daemon/localisation_config.h"
#include "daemon/server/pose_message.h"

namespace wsdf::runtime {

/// One scan localised against the loaded map, as the pipeline publishes it.
struct LocalisedPose {
  LocalisationResult result;
  daemon::TrackingState state = daemon::TrackingState::kInitialising;
};

/// The daemon's localisation-only mode: a saved SLAM state (daemon/state/ file) loaded at start and the
/// core Localiser tracking every scan against its frozen submaps; nothing is ever written to the map.
/// AddScan runs on the front-end thread; the requests (set_pose, relocalise) and StatusJson come from any
/// thread and are applied by the front-end thread before its next scan. A relocalise request makes the
/// Localiser forget its pose (Localiser::Forget), so that it searches the whole map as at start.
///
/// States (docs/PROTOCOL.md): initialising until a first pose is found and confirmed (the Localiser's
/// whole-map search, or set_pose); then `relocalised` on the first tracked scan, `tracking` while scans
/// match, `lost` while they do not (the Localiser relocalises by itself), `relocalised` again once found.
class LocalisationMode {
 public:
  /// Loads `file` (daemon/state/ format; `configured` are the daemon's front-end options, the map imposes
  /// its own shape) and builds the Localiser; with a `vocabulary` file it relocalises by appearance
  /// (BowRelocalisationCandidateSource, its database built here from the map's submaps), else by branch
  /// and bound over the submaps. nullptr with `*error` (which file, what is wrong) on failure.
  static std::unique_ptr<LocalisationMode> Load(const std::filesystem::path& file,
                                                const FrontEndOptions& configured,
                                                const LocalisationConfig& options,
                                                const std::filesystem::path& vocabulary, std::string* error);

  LocalisationMode(SlamState map, const LocalisationConfig& options,
                   std::shared_ptr<const Vocabulary> vocabulary = nullptr);

  /// Front-end thread: localises one scan.
  LocalisedPose AddScan(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base);

  /// Any thread: the robot is at `T_map_base` (applied before the next scan).
  void RequestSetPose(const Pose2D& T_map_base);
  /// Any thread: forget the pose and search the whole map (applied before the next scan).
  void RequestRelocalise();
  /// Any thread: counters of the localiser and of the requests.
  nlohmann::json StatusJson() const;

  const SlamState& map() const { return map_; }
  /// How a lost robot is found, for the start-up log.
  std::string RelocalisationDescription() const;

 private:
  void ApplyRequests();
  daemon::TrackingState StateFor(const LocalisationResult& result);

  const SlamState map_;
  const LocalisationConfig options_;
  // Owned by localiser_ (kept by Forget()); null without a vocabulary. Its database_build_ms() is fixed at
  // construction, so any thread may read it.
  BowRelocalisationCandidateSource* bow_ = nullptr;
  std::unique_ptr<Localiser> localiser_;  // front-end thread
  bool tracked_since_found_ = false;      // front-end thread: a `relocalised` was reported for this find
  mutable std::mutex mutex_;              // guards the members below
  bool set_pose_pending_ = false;
  Pose2D pending_T_map_base_;
  bool relocalise_pending_ = false;
  LocaliserStats stats_;
  std::size_t bow_queries_ = 0;
  std::string status_ = "uninitialised";
  std::uint64_t set_pose_requests_ = 0;
  std::uint64_t relocalise_requests_ = 0;
  std::uint64_t relocalised_ = 0;  // times a pose was found (reported `relocalised`)
};

}  // namespace wsdf::runtime
