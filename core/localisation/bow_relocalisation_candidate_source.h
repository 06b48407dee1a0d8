#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/localisation/relocalisation_candidate_source.h"
#include "core/relocalisation/query_map_builder.h"
#include "core/relocalisation/relocaliser.h"
#include "core/relocalisation/vocabulary.h"
#include "core/slam/slam_state.h"

namespace wsdf {

struct BowRelocalisationOptions {
  RelocaliserOptions relocaliser = DefaultRelocaliserOptions();
  /// The query: a local map of the last `window_scans` scans (fewer while fewer have been seen, never fewer
  /// than `min_window_scans`). A window that straddles a kidnapping mixes two places; when the full window
  /// finds nothing, the last `min_window_scans` alone are tried.
  std::size_t window_scans = 8;
  std::size_t min_window_scans = 3;
  /// Verification points of the query: one per square of this size, metres.
  double point_spacing_m = 0.25;

  static RelocaliserOptions DefaultRelocaliserOptions();
  std::string Validate() const;
};

/// Relocalisation by appearance for the Localiser: a Relocaliser (bag of words, RANSAC, windowed branch and
/// bound, LM) over every submap of the loaded map, built once at construction (from the map's saved
/// descriptions where they fit). It keeps the last scans it
/// observes; when the localiser is lost it builds a query map from them with a fresh front-end, relocalises
/// it with no prior, and proposes the accepted pose (never an ambiguous one) as a verified candidate, so the
/// localiser only refines it and confirms it over the next scans. Wherever the robot was carried, the
/// whole map is searched. Pure computation; not thread-safe.
class BowRelocalisationCandidateSource final : public RelocalisationCandidateSource {
 public:
  BowRelocalisationCandidateSource(const SlamState& map, std::shared_ptr<const Vocabulary> vocabulary,
                                   const BowRelocalisationOptions& options);

  void Observe(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base) override;
  std::vector<RelocalisationCandidate> Candidates(const SlamState& map,
                                                  std::span<const Eigen::Vector2d> points_sensor,
                                                  const std::optional<Pose2D>& T_global_base_hint) override;

  /// The last relocalisation's answer (status, confidence, timings) for logs and clients.
  const RelocalisationResult& last_result() const { return last_result_; }
  std::size_t queries() const { return queries_; }
  /// Time to fill the database at construction: the descriptions saved with the map are used where they
  /// were made with this vocabulary and these feature options; the other submaps are described afresh.
  double database_build_ms() const { return database_build_ms_; }
  std::size_t submaps_from_map() const { return submaps_from_map_; }
  /// Why the first submap described afresh was not taken from the map (empty when none was).
  const std::string& why_described() const { return why_described_; }

 private:
  RelocalisationResult Query(std::size_t scans) const;

  BowRelocalisationOptions options_;
  Pose2D T_base_sensor_;
  Relocaliser relocaliser_;
  QueryMapBuilder builder_;
  std::deque<QueryMapBuilder::Scan> window_;
  RelocalisationResult last_result_;
  std::size_t queries_ = 0;
  double database_build_ms_ = 0.0;
  std::size_t submaps_from_map_ = 0;
  std::string why_described_;
};

}  // namespace wsdf
