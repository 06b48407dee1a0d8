#include "core/relocalisation/bow_loop_closure_proposer.h"

#include <cassert>
#include <utility>

#include "core/matching/probability_grid.h"

namespace wsdf {

RelocaliserOptions BowLoopClosureProposer::DefaultOptions() {
  RelocaliserOptions options;
  options.top_k = 16;
  options.whole_submap_candidates = 0;
  // A wrong loop closure bends the map: a proposal needs one match at the accept score. Corroboration by a
  // second submap was measured for relocalisation queries only (BENCHMARKS §13.5).
  options.corroboration_min_score = 0.0;
  return options;
}

BowLoopClosureProposer::BowLoopClosureProposer(std::shared_ptr<const Vocabulary> vocabulary,
                                               const RelocaliserOptions& options)
    : relocaliser_(std::move(vocabulary), options) {}

void BowLoopClosureProposer::AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid) {
  const auto described = described_.find(submap->id());
  if (described == described_.end()) {
    relocaliser_.AddSubmap(std::move(submap), T_global_grid);
    return;
  }
  SubmapAppearance appearance = std::move(described->second);
  described_.erase(described);
  relocaliser_.AddSubmap(std::move(submap), T_global_grid, std::move(appearance));
}

void BowLoopClosureProposer::SetSubmapPose(int submap_id, const Pose2D& T_global_grid) {
  [[maybe_unused]] const bool known = relocaliser_.SetSubmapPose(submap_id, T_global_grid);
  assert(known && "SetSubmapPose of a submap never added");
}

std::optional<LoopClosureProposal> BowLoopClosureProposer::Propose(
    std::shared_ptr<const Submap> query, const Pose2D& T_grid_sensor,
    std::span<const Eigen::Vector2d> points_sensor) {
  ++queries_;
  const ProbabilityGrid grid = ProbabilityGrid::FromOccupancyGrid(query->grid());
  const auto [it, inserted] = described_.try_emplace(query->id());
  if (inserted) it->second = relocaliser_.Describe(grid);
  if (relocaliser_.num_submaps() == 0) return std::nullopt;
  const RelocalisationResult result = relocaliser_.Relocalise(it->second, grid, T_grid_sensor, points_sensor);
  if (result.status == RelocalisationStatus::kAmbiguous) ++ambiguous_;
  if (result.status != RelocalisationStatus::kAccepted) return std::nullopt;
  ++accepted_;
  return LoopClosureProposal{result.submap_id, result.T_global_sensor, result.score};
}

}  // namespace wsdf
