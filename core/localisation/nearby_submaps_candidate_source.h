#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/localisation/relocalisation_candidate_source.h"

namespace wsdf {

/// The default relocalisation candidates: every submap whose centre lies within `search_distance_m` of the
/// hint (all submaps when there is no hint), each searched over its whole area at every rotation. At most
/// `max_per_scan` per call; successive calls go round the rest, so that a long lost spell tries them all.
/// Not thread-safe.
class NearbySubmapsCandidateSource final : public RelocalisationCandidateSource {
 public:
  NearbySubmapsCandidateSource(double search_distance_m, std::size_t max_per_scan)
      : search_distance_m_(search_distance_m), max_per_scan_(max_per_scan) {}

  std::vector<RelocalisationCandidate> Candidates(const SlamState& map,
                                                  std::span<const Eigen::Vector2d> points_sensor,
                                                  const std::optional<Pose2D>& T_global_base_hint) override;

 private:
  double search_distance_m_;
  std::size_t max_per_scan_;
  std::size_t next_ = 0;  // round-robin position in the sorted candidate list
};

}  // namespace wsdf
