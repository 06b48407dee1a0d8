#include "core/localisation/nearby_submaps_candidate_source.h"

#include <algorithm>
#include <utility>

#include "core/localisation/scan_grid_score.h"
#include "core/slam/slam_state.h"

namespace wsdf {

std::vector<RelocalisationCandidate> NearbySubmapsCandidateSource::Candidates(
    const SlamState& map, std::span<const Eigen::Vector2d>, const std::optional<Pose2D>& T_global_base_hint) {
  std::vector<std::pair<double, std::size_t>> nearby;  // (distance, submap index)
  for (std::size_t i = 0; i < map.submaps.size(); ++i) {
    const double distance_m =
        T_global_base_hint.has_value()
            ? (SubmapCentreGlobal(map.submaps[i]) - T_global_base_hint->translation()).norm()
            : 0.0;
    if (distance_m <= search_distance_m_) nearby.emplace_back(distance_m, i);
  }
  std::sort(nearby.begin(), nearby.end());  // ties by index: deterministic
  std::vector<RelocalisationCandidate> candidates;
  const std::size_t count = std::min(max_per_scan_, nearby.size());
  for (std::size_t k = 0; k < count; ++k) {
    candidates.push_back({nearby[(next_ + k) % nearby.size()].second, std::nullopt});
  }
  next_ = nearby.empty() ? 0 : (next_ + count) % nearby.size();
  return candidates;
}

}  // namespace wsdf
