#include "core/localisation/bow_relocalisation_candidate_source.h"

#include <cassert>
#include <chrono>
#include <utility>

#include "core/localisation/saved_submap_appearance.h"

namespace wsdf {

RelocaliserOptions BowRelocalisationOptions::DefaultRelocaliserOptions() {
  RelocaliserOptions options;
  options.top_k = 16;  // RANSAC is cheap: look at more candidates than the bag of words ranks well
  // The whole-submap fallback costs 0.1-0.8 s per query that finds nothing (BENCHMARKS §13.2), on the
  // localiser's (the front-end's) thread: off unless configured (localisation.appearance).
  options.whole_submap_candidates = 0;
  return options;
}

std::string BowRelocalisationOptions::Validate() const {
  if (std::string e = relocaliser.Validate(); !e.empty()) return "relocaliser: " + e;
  if (min_window_scans < 1 || window_scans < min_window_scans)
    return "window_scans must be >= min_window_scans >= 1";
  if (!(point_spacing_m > 0.0)) return "point_spacing_m must be > 0";
  return {};
}

BowRelocalisationCandidateSource::BowRelocalisationCandidateSource(
    const SlamState& map, std::shared_ptr<const Vocabulary> vocabulary,
    const BowRelocalisationOptions& options)
    : options_(options),
      T_base_sensor_(map.front_end.T_base_sensor),
      relocaliser_(std::move(vocabulary), options.relocaliser),
      builder_(QueryMapOptions::ForMap(map.front_end, options.point_spacing_m)) {
  assert(options_.Validate().empty());
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < map.submaps.size(); ++i) {
    const SlamStateSubmap& submap = map.submaps[i];
    std::string why;
    if (std::optional<SubmapAppearance> saved = SavedAppearance(relocaliser_, map, i, &why)) {
      relocaliser_.AddSubmap(submap.submap, submap.T_global_grid(), std::move(*saved));
      ++submaps_from_map_;
    } else {
      if (why_described_.empty()) why_described_ = why;
      relocaliser_.AddSubmap(submap.submap, submap.T_global_grid());
    }
  }
  database_build_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void BowRelocalisationCandidateSource::Observe(const LaserScan& scan,
                                               const std::optional<Pose2D>& T_odom_base) {
  window_.push_back({scan, T_odom_base});
  while (window_.size() > options_.window_scans) window_.pop_front();
}

RelocalisationResult BowRelocalisationCandidateSource::Query(std::size_t scans) const {
  const std::vector<QueryMapBuilder::Scan> window(window_.end() - static_cast<std::ptrdiff_t>(scans),
                                                  window_.end());
  const QueryMap query = builder_.Build(window);
  return relocaliser_.Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
}

std::vector<RelocalisationCandidate> BowRelocalisationCandidateSource::Candidates(
    const SlamState& map, std::span<const Eigen::Vector2d>, const std::optional<Pose2D>&) {
  std::vector<RelocalisationCandidate> candidates;
  if (window_.size() < options_.min_window_scans) return candidates;
  ++queries_;
  last_result_ = Query(window_.size());
  if (last_result_.status != RelocalisationStatus::kAccepted && window_.size() > options_.min_window_scans) {
    ++queries_;
    last_result_ = Query(options_.min_window_scans);
  }
  if (last_result_.status != RelocalisationStatus::kAccepted) return candidates;
  const auto index = static_cast<std::size_t>(last_result_.submap_id);
  if (index >= map.submaps.size()) return candidates;
  candidates.push_back({index, last_result_.T_global_sensor * T_base_sensor_.inverse(), true});
  return candidates;
}

}  // namespace wsdf
