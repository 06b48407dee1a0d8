#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"

namespace wsdf {

struct SlamState;

/// One place to search for a lost (or not yet localised) robot: a frozen submap of the loaded map and, if
/// known, a guess of the robot's global pose there (the centre of the branch-and-bound window); without a
/// guess the whole submap is searched at every rotation.
struct RelocalisationCandidate {
  std::size_t submap_index = 0;  ///< Into SlamState::submaps.
  std::optional<Pose2D> T_global_base_guess;
  /// The source has already verified the guess (e.g. the bag of words + branch and bound of a Relocaliser):
  /// the localiser only refines and scores it, without a branch-and-bound search of its own.
  bool verified = false;
};

/// Where Localiser looks when it has lost track: today the submaps near the last good pose
/// (NearbySubmapsCandidateSource); later a bag-of-words place recogniser (core/relocalisation/) can propose
/// the submaps that look like the scan. Called on the localiser's thread only.
class RelocalisationCandidateSource {
 public:
  virtual ~RelocalisationCandidateSource() = default;
  /// Every scan given to the localiser, before it is localised (a source that builds its own query from the
  /// last scans keeps them; the default ignores them).
  virtual void Observe(const LaserScan& /*scan*/, const std::optional<Pose2D>& /*T_odom_base*/) {}
  /// Candidates for this scan, best first (the localiser tries them in order, within its budget).
  /// `T_global_base_hint` is the last pose the localiser trusted (nullopt when it never had one).
  virtual std::vector<RelocalisationCandidate> Candidates(
      const SlamState& map, std::span<const Eigen::Vector2d> points_sensor,
      const std::optional<Pose2D>& T_global_base_hint) = 0;
};

}  // namespace wsdf
