#include "core/relocalisation/relocaliser.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>

namespace wsdf {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct Relocaliser::Entry {
  std::shared_ptr<const Submap> submap;
  Pose2D T_global_grid;
  std::unique_ptr<BranchAndBoundScanMatcher> matcher;
};

std::string RelocaliserOptions::Validate() const {
  if (std::string e = features.Validate(); !e.empty()) return std::string("features: ") + e;
  if (std::string e = verification.Validate(); !e.empty()) return std::string("verification: ") + e;
  if (top_k < 1) return "top_k must be >= 1";
  if (!(accept_score > 0.0 && accept_score <= 1.0)) return "accept_score must be in (0, 1]";
  if (!(ambiguity_margin >= 0.0 && ambiguity_margin < 1.0)) return "ambiguity_margin must be in [0, 1)";
  if (!(distinct_translation_m > 0.0) || !(distinct_rotation_rad > 0.0))
    return "distinct_translation_m and distinct_rotation_rad must be > 0";
  if (!(max_refinement_correction_m > 0.0)) return "max_refinement_correction_m must be > 0";
  return {};
}

std::string_view ToString(RelocalisationStatus status) {
  switch (status) {
    case RelocalisationStatus::kAccepted:
      return "accepted";
    case RelocalisationStatus::kAmbiguous:
      return "ambiguous";
    case RelocalisationStatus::kNotFound:
      return "not_found";
  }
  return "unknown";
}

Relocaliser::Relocaliser(std::shared_ptr<const Vocabulary> vocabulary, const RelocaliserOptions& options)
    : vocabulary_(std::move(vocabulary)), options_(options), extractor_(options.features) {
  assert(vocabulary_ != nullptr);
  assert(options_.Validate().empty());
}

Relocaliser::~Relocaliser() = default;

std::size_t Relocaliser::AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid) {
  const ProbabilityGrid grid = ProbabilityGrid::FromOccupancyGrid(submap->grid());
  const SubmapFeatures features = extractor_.Extract(grid);
  database_.Add(submap->id(), vocabulary_->Transform(features.descriptors));
  auto entry = std::make_unique<Entry>();
  entry->submap = std::move(submap);
  entry->T_global_grid = T_global_grid;
  entry->matcher = std::make_unique<BranchAndBoundScanMatcher>(grid, options_.verification);
  entries_.push_back(std::move(entry));
  return features.descriptors.size();
}

RelocalisationCandidate Relocaliser::Verify(const Entry& entry, double bow_score,
                                            std::span<const Eigen::Vector2d> points_sensor) const {
  const auto start = std::chrono::steady_clock::now();
  RelocalisationCandidate candidate;
  candidate.submap_id = entry.submap->id();
  candidate.bow_score = bow_score;
  const BranchAndBoundResult coarse = entry.matcher->MatchFullWindow(points_sensor);
  candidate.found = coarse.found;
  candidate.match_score = coarse.score;
  Pose2D T_grid_sensor = coarse.T_map_sensor;
  if (coarse.found && options_.refine) {
    const ScanMatchResult refined = entry.submap->matcher().Match(points_sensor, coarse.T_map_sensor);
    const Pose2D correction = coarse.T_map_sensor.inverse() * refined.T_map_sensor;
    if (refined.usable() && correction.translation().norm() <= options_.max_refinement_correction_m)
      T_grid_sensor = refined.T_map_sensor;
  }
  candidate.T_global_sensor = entry.T_global_grid * T_grid_sensor;
  candidate.verify_ms = MsSince(start);
  return candidate;
}

void Relocaliser::Decide(RelocalisationResult* result) const {
  const std::vector<RelocalisationCandidate>& candidates = result->diagnostics.candidates;
  const RelocalisationCandidate* best = nullptr;
  for (const RelocalisationCandidate& c : candidates)
    if (c.found && (best == nullptr || c.match_score > best->match_score)) best = &c;
  if (best == nullptr) return;
  double second = 0.0;  // best score at a pose distinct from the best one
  for (const RelocalisationCandidate& c : candidates) {
    if (!c.found || &c == best) continue;
    const Pose2D delta = best->T_global_sensor.inverse() * c.T_global_sensor;
    const bool distinct = delta.translation().norm() > options_.distinct_translation_m ||
                          std::abs(NormalizeAngle(delta.yaw())) > options_.distinct_rotation_rad;
    if (distinct) second = std::max(second, c.match_score);
  }
  result->score = best->match_score;
  result->submap_id = best->submap_id;
  const double separation =
      options_.ambiguity_margin > 0.0
          ? std::min(1.0, (best->match_score - second) / (4.0 * options_.ambiguity_margin))
          : 1.0;
  result->confidence = std::clamp(best->match_score * separation, 0.0, 1.0);
  if (best->match_score < options_.accept_score) return;  // not found
  if (second >= options_.accept_score - options_.ambiguity_margin &&
      best->match_score - second < options_.ambiguity_margin) {
    result->status = RelocalisationStatus::kAmbiguous;
    return;
  }
  result->status = RelocalisationStatus::kAccepted;
  result->T_global_sensor = best->T_global_sensor;
}

RelocalisationResult Relocaliser::Relocalise(const ProbabilityGrid& query_map,
                                             std::span<const Eigen::Vector2d> points_sensor) const {
  const auto start = std::chrono::steady_clock::now();
  RelocalisationResult result;
  const SubmapFeatures features = extractor_.Extract(query_map);
  result.diagnostics.query_features = features.descriptors.size();
  result.diagnostics.extract_ms = MsSince(start);
  const auto bow_start = std::chrono::steady_clock::now();
  const BowVector bow = vocabulary_->Transform(features.descriptors);
  const std::vector<BowCandidate> candidates = database_.Query(bow, static_cast<std::size_t>(options_.top_k));
  result.diagnostics.bow_ms = MsSince(bow_start);
  const auto verify_start = std::chrono::steady_clock::now();
  for (const BowCandidate& candidate : candidates) {
    // Entries are added in order, so the database entry of a map index is found by a scan (few hundred).
    for (const auto& entry : entries_) {
      if (entry->submap->id() != candidate.map_index) continue;
      result.diagnostics.candidates.push_back(Verify(*entry, candidate.score, points_sensor));
      break;
    }
  }
  result.diagnostics.verify_ms = MsSince(verify_start);
  Decide(&result);
  result.diagnostics.total_ms = MsSince(start);
  return result;
}

RelocalisationResult Relocaliser::RelocaliseBruteForce(std::span<const Eigen::Vector2d> points_sensor) const {
  const auto start = std::chrono::steady_clock::now();
  RelocalisationResult result;
  for (const auto& entry : entries_)
    result.diagnostics.candidates.push_back(Verify(*entry, 0.0, points_sensor));
  result.diagnostics.verify_ms = MsSince(start);
  Decide(&result);
  result.diagnostics.total_ms = MsSince(start);
  return result;
}

}  // namespace wsdf
