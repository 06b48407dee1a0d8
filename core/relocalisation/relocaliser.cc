#include "core/relocalisation/relocaliser.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <utility>

namespace wsdf {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct Relocaliser::Entry {
  std::shared_ptr<const Submap> submap;
  Pose2D T_global_grid;
  SubmapFeatures features;
  BranchAndBoundOptions matcher_options;  // window: the hypothesis window
  // Built on the entry's first verification (its precomputation costs ~10 ms per submap, most of a map's
  // database build otherwise); call_once keeps Relocalise const and thread-safe.
  mutable std::once_flag matcher_once;
  mutable std::unique_ptr<BranchAndBoundScanMatcher> matcher;

  mutable std::once_flag histogram_once;
  mutable WallDirectionHistogram histogram;

  const WallDirectionHistogram& Histogram() const {
    std::call_once(histogram_once, [this] {
      histogram = WallDirectionHistogram::FromGrid(ProbabilityGrid::FromOccupancyGrid(submap->grid()));
    });
    return histogram;
  }

  const BranchAndBoundScanMatcher& Matcher() const {
    std::call_once(matcher_once, [this] {
      matcher = std::make_unique<BranchAndBoundScanMatcher>(
          ProbabilityGrid::FromOccupancyGrid(submap->grid()), matcher_options);
    });
    return *matcher;
  }
};

BranchAndBoundOptions RelocaliserOptions::DefaultVerificationOptions() {
  BranchAndBoundOptions options;
  options.max_range_m = 15.0;
  options.min_score = 0.4;
  return options;
}

std::string RelocaliserOptions::Validate() const {
  if (std::string e = features.Validate(); !e.empty()) return std::string("features: ") + e;
  if (std::string e = verification.Validate(); !e.empty()) return std::string("verification: ") + e;
  if (std::string e = geometry.Validate(); !e.empty()) return std::string("geometry: ") + e;
  if (min_query_features < 0) return "min_query_features must be >= 0";
  if (top_k < 1) return "top_k must be >= 1";
  if (max_verified < 1) return "max_verified must be >= 1";
  if (lookalike_min_inliers < 2) return "lookalike_min_inliers must be >= 2";
  if (!(hypothesis_window_m > 0.0) || !(hypothesis_window_rad > 0.0))
    return "hypothesis_window_m and hypothesis_window_rad must be > 0";
  if (!(accept_score > 0.0 && accept_score <= 1.0)) return "accept_score must be in (0, 1]";
  if (!(ambiguity_margin >= 0.0 && ambiguity_margin < 1.0)) return "ambiguity_margin must be in [0, 1)";
  if (!(distinct_translation_m > 0.0) || !(distinct_rotation_rad > 0.0))
    return "distinct_translation_m and distinct_rotation_rad must be > 0";
  if (!(max_refinement_correction_m > 0.0)) return "max_refinement_correction_m must be > 0";
  if (whole_submap_candidates < 0 || whole_submap_rotations < 1 || !(whole_submap_window_rad > 0.0))
    return "whole_submap_candidates must be >= 0, whole_submap_rotations >= 1, whole_submap_window_rad > 0";
  if (!(whole_submap_accept_score > 0.0 && whole_submap_accept_score <= 1.0))
    return "whole_submap_accept_score must be in (0, 1]";
  if (!(corroboration_min_score >= 0.0 && corroboration_min_score <= 1.0))
    return "corroboration_min_score must be in [0, 1]";
  if (!(corroboration_translation_m > 0.0) || !(corroboration_rotation_rad > 0.0))
    return "corroboration_translation_m and corroboration_rotation_rad must be > 0";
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
    : vocabulary_(std::move(vocabulary)),
      options_(options),
      vocabulary_id_(vocabulary_->Id()),
      features_id_(options.features.Id()),
      extractor_(options.features),
      verifier_(options.geometry) {
  assert(vocabulary_ != nullptr);
  assert(options_.Validate().empty());
}

Relocaliser::~Relocaliser() = default;

SubmapAppearance Relocaliser::Describe(const Submap& submap) const {
  return Describe(ProbabilityGrid::FromOccupancyGrid(submap.grid()));
}

SubmapAppearance Relocaliser::Describe(const ProbabilityGrid& grid) const {
  SubmapAppearance appearance;
  appearance.features = extractor_.Extract(grid);
  appearance.bow = vocabulary_->Transform(appearance.features.descriptors);
  return appearance;
}

std::size_t Relocaliser::AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid) {
  SubmapAppearance appearance = Describe(*submap);
  return AddSubmap(std::move(submap), T_global_grid, std::move(appearance));
}

std::size_t Relocaliser::AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid,
                                   SubmapAppearance appearance) {
  assert(appearance.features.keypoints_m.size() == appearance.features.descriptors.size());
  auto entry = std::make_unique<Entry>();
  entry->features = std::move(appearance.features);
  database_.Add(submap->id(), appearance.bow);
  BranchAndBoundOptions window = options_.verification;
  window.window_x_m = options_.hypothesis_window_m;
  window.window_y_m = options_.hypothesis_window_m;
  window.window_yaw_rad = options_.hypothesis_window_rad;
  entry->matcher_options = window;
  entry->submap = std::move(submap);
  entry->T_global_grid = T_global_grid;
  const std::size_t count = entry->features.descriptors.size();
  entries_.push_back(std::move(entry));
  return count;
}

bool Relocaliser::SetSubmapPose(int submap_id, const Pose2D& T_global_grid) {
  for (const auto& entry : entries_) {
    if (entry->submap->id() != submap_id) continue;
    entry->T_global_grid = T_global_grid;
    return true;
  }
  return false;
}

const Relocaliser::Entry* Relocaliser::FindEntry(int submap_id) const {
  // Entries are added in order, so the entry of a map index is found by a scan (few hundred).
  for (const auto& entry : entries_)
    if (entry->submap->id() == submap_id) return entry.get();
  return nullptr;
}

void Relocaliser::Verify(const Entry& entry, std::span<const Eigen::Vector2d> points_sensor, bool full_window,
                         const Pose2D& T_grid_sensor_guess, VerifiedCandidate* candidate) const {
  const auto start = std::chrono::steady_clock::now();
  candidate->searched = true;
  const BranchAndBoundScanMatcher& matcher = entry.Matcher();
  Refine(entry, points_sensor,
         full_window ? matcher.MatchFullWindow(points_sensor)
                     : matcher.Match(T_grid_sensor_guess, points_sensor),
         candidate);
  candidate->verify_ms += MsSince(start);
}

void Relocaliser::Refine(const Entry& entry, std::span<const Eigen::Vector2d> points_sensor,
                         const BranchAndBoundResult& coarse, VerifiedCandidate* candidate) const {
  candidate->found = coarse.found;
  candidate->match_score = coarse.score;
  Pose2D T_grid_sensor = coarse.T_map_sensor;
  if (coarse.found && options_.refine) {
    const ScanMatchResult refined = entry.submap->matcher().Match(points_sensor, coarse.T_map_sensor);
    const Pose2D correction = coarse.T_map_sensor.inverse() * refined.T_map_sensor;
    if (refined.usable() && correction.translation().norm() <= options_.max_refinement_correction_m)
      T_grid_sensor = refined.T_map_sensor;
  }
  candidate->T_global_sensor = entry.T_global_grid * T_grid_sensor;
}

void Relocaliser::SearchWholeSubmaps(const ProbabilityGrid& query_map, const Pose2D& T_local_sensor,
                                     std::span<const Eigen::Vector2d> points_sensor,
                                     const std::vector<const Entry*>& entries,
                                     RelocalisationResult* result) const {
  const auto start = std::chrono::steady_clock::now();
  RelocalisationDiagnostics& diagnostics = result->diagnostics;
  const WallDirectionHistogram query = WallDirectionHistogram::FromGrid(query_map);
  const std::size_t count =
      std::min(entries.size(), static_cast<std::size_t>(options_.whole_submap_candidates));
  for (std::size_t i = 0; i < count; ++i) {  // in bag-of-words order
    const Entry& entry = *entries[i];
    std::vector<double> yaws_rad;
    for (const double rotation : query.RotationsOnto(entry.Histogram(), options_.whole_submap_rotations)) {
      yaws_rad.push_back(rotation + T_local_sensor.yaw());
      yaws_rad.push_back(rotation + std::numbers::pi + T_local_sensor.yaw());
    }
    if (yaws_rad.empty()) continue;
    const auto search_start = std::chrono::steady_clock::now();
    VerifiedCandidate found;
    Refine(
        entry, points_sensor,
        entry.Matcher().MatchFullWindowAtRotations(points_sensor, yaws_rad, options_.whole_submap_window_rad),
        &found);
    VerifiedCandidate& candidate = diagnostics.candidates[i];
    candidate.searched = true;
    candidate.whole_submap = true;
    candidate.verify_ms += MsSince(search_start);
    ++diagnostics.whole_submap_searches;
    if (found.found && (!candidate.found || found.match_score > candidate.match_score)) {
      candidate.found = true;
      candidate.whole_submap_pose = true;
      candidate.match_score = found.match_score;
      candidate.T_global_sensor = found.T_global_sensor;
    }
  }
  diagnostics.whole_submap_ms = MsSince(start);
}

double Relocaliser::BestDistinctScore(const std::vector<VerifiedCandidate>& candidates,
                                      const VerifiedCandidate& of) const {
  double best = 0.0;
  for (const VerifiedCandidate& c : candidates) {
    if (!c.found || &c == &of) continue;
    const Pose2D delta = of.T_global_sensor.inverse() * c.T_global_sensor;
    const bool distinct = delta.translation().norm() > options_.distinct_translation_m ||
                          std::abs(NormalizeAngle(delta.yaw())) > options_.distinct_rotation_rad;
    if (distinct) best = std::max(best, c.match_score);
  }
  return best;
}

void Relocaliser::SetBest(const VerifiedCandidate& best, double second, RelocalisationResult* result) const {
  result->score = best.match_score;
  result->submap_id = best.submap_id;
  const double separation =
      options_.ambiguity_margin > 0.0
          ? std::min(1.0, (best.match_score - second) / (4.0 * options_.ambiguity_margin))
          : 1.0;
  result->confidence = std::clamp(best.match_score * separation, 0.0, 1.0);
}

void Relocaliser::Decide(RelocalisationResult* result, bool corroborate) const {
  const std::vector<VerifiedCandidate>& candidates = result->diagnostics.candidates;
  const VerifiedCandidate* best = nullptr;
  for (const VerifiedCandidate& c : candidates)
    if (c.found && (best == nullptr || c.match_score > best->match_score)) best = &c;
  if (best == nullptr) return;
  const double second = BestDistinctScore(candidates, *best);
  SetBest(*best, second, result);
  // A whole-submap search tries far more poses than a hypothesis window, so its best wrong pose scores
  // higher: it needs more to be accepted.
  const double needed = best->whole_submap
                            ? std::max(options_.accept_score, options_.whole_submap_accept_score)
                            : options_.accept_score;
  if (best->match_score < needed) {
    if (corroborate) DecideCorroborated(result);
    return;
  }
  if (second >= options_.accept_score - options_.ambiguity_margin &&
      best->match_score - second < options_.ambiguity_margin) {
    result->status = RelocalisationStatus::kAmbiguous;
    return;
  }
  result->status = RelocalisationStatus::kAccepted;
  result->T_global_sensor = best->T_global_sensor;
}

void Relocaliser::DecideCorroborated(RelocalisationResult* result) const {
  if (!(options_.corroboration_min_score > 0.0)) return;
  const std::vector<VerifiedCandidate>& candidates = result->diagnostics.candidates;
  const VerifiedCandidate* best = nullptr;
  const VerifiedCandidate* partner = nullptr;
  for (const VerifiedCandidate& c : candidates) {
    if (!c.found || c.match_score < options_.corroboration_min_score ||
        (best != nullptr && c.match_score <= best->match_score))
      continue;
    for (const VerifiedCandidate& other : candidates) {  // one candidate per submap: another submap
      if (&other == &c || !other.found) continue;
      const Pose2D delta = c.T_global_sensor.inverse() * other.T_global_sensor;
      if (delta.translation().norm() <= options_.corroboration_translation_m &&
          std::abs(NormalizeAngle(delta.yaw())) <= options_.corroboration_rotation_rad) {
        best = &c;
        partner = &other;
        break;
      }
    }
  }
  if (best == nullptr) return;  // not found
  // No distinct pose may score near (or above) the corroborated one.
  const double second = BestDistinctScore(candidates, *best);
  SetBest(*best, second, result);
  if (best->match_score - second < options_.ambiguity_margin) {
    result->status = RelocalisationStatus::kAmbiguous;
    return;
  }
  result->status = RelocalisationStatus::kAccepted;
  result->T_global_sensor = best->T_global_sensor;
  result->corroborating_submap_id = partner->submap_id;
}

RelocalisationResult Relocaliser::Relocalise(const ProbabilityGrid& query_map, const Pose2D& T_local_sensor,
                                             std::span<const Eigen::Vector2d> points_sensor) const {
  const auto start = std::chrono::steady_clock::now();
  SubmapAppearance query;
  query.features = extractor_.Extract(query_map);
  const double extract_ms = MsSince(start);
  const auto bow_start = std::chrono::steady_clock::now();
  query.bow = vocabulary_->Transform(query.features.descriptors);
  const double bow_ms = MsSince(bow_start);
  RelocalisationResult result = Relocalise(query, query_map, T_local_sensor, points_sensor);
  result.diagnostics.extract_ms = extract_ms;
  result.diagnostics.bow_ms += bow_ms;
  result.diagnostics.total_ms = MsSince(start);
  return result;
}

RelocalisationResult Relocaliser::Relocalise(const SubmapAppearance& query_appearance,
                                             const ProbabilityGrid& query_map, const Pose2D& T_local_sensor,
                                             std::span<const Eigen::Vector2d> points_sensor) const {
  const auto start = std::chrono::steady_clock::now();
  RelocalisationResult result;
  RelocalisationDiagnostics& diagnostics = result.diagnostics;
  const SubmapFeatures& features = query_appearance.features;
  diagnostics.query_features = features.descriptors.size();
  if (diagnostics.query_features < static_cast<std::size_t>(options_.min_query_features)) {
    diagnostics.too_few_features = true;
    diagnostics.total_ms = MsSince(start);
    return result;
  }
  const auto bow_start = std::chrono::steady_clock::now();
  const std::vector<BowCandidate> ranked =
      database_.Query(query_appearance.bow, static_cast<std::size_t>(options_.top_k));
  diagnostics.bow_ms = MsSince(bow_start);
  std::vector<const Entry*> entries;
  for (const BowCandidate& c : ranked) {
    const Entry* entry = FindEntry(c.map_index);
    if (entry == nullptr) continue;
    entries.push_back(entry);
    diagnostics.candidates.push_back({});
    diagnostics.candidates.back().submap_id = c.map_index;
    diagnostics.candidates.back().bow_score = c.score;
  }
  if (!options_.geometric_verification) {
    const auto verify_start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < entries.size(); ++i)
      Verify(*entries[i], points_sensor, true, Pose2D(), &diagnostics.candidates[i]);
    diagnostics.verify_ms = MsSince(verify_start);
    Decide(&result, true);
    diagnostics.total_ms = MsSince(start);
    return result;
  }
  const auto ransac_start = std::chrono::steady_clock::now();
  const KeypointSet query{features.keypoints_m, features.descriptors};
  std::vector<Pose2D> T_grid_sensor_guess(entries.size());
  std::vector<std::size_t> with_hypothesis;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const SubmapFeatures& f = entries[i]->features;
    const GeometricHypothesis h = verifier_.Estimate(query, KeypointSet{f.keypoints_m, f.descriptors});
    VerifiedCandidate& candidate = diagnostics.candidates[i];
    candidate.descriptor_matches = h.matches;
    candidate.inliers = h.inliers;
    candidate.has_hypothesis = h.found;
    if (h.inliers < 2) continue;  // no transform at all
    T_grid_sensor_guess[i] = h.T_target_source * T_local_sensor;
    candidate.T_global_sensor_hypothesis = entries[i]->T_global_grid * T_grid_sensor_guess[i];
    with_hypothesis.push_back(i);
  }
  // Most inliers first (ties: the better bag-of-words rank).
  std::stable_sort(with_hypothesis.begin(), with_hypothesis.end(), [&](std::size_t a, std::size_t b) {
    return diagnostics.candidates[a].inliers > diagnostics.candidates[b].inliers;
  });
  // A candidate below min_inliers is still searched when it comes close to the best one (a look-alike
  // place whose RANSAC was unlucky must not be skipped, or the ambiguity would go unseen).
  const std::size_t best_inliers =
      with_hypothesis.empty() ? 0 : diagnostics.candidates[with_hypothesis[0]].inliers;
  std::erase_if(with_hypothesis, [&](std::size_t i) {
    const VerifiedCandidate& c = diagnostics.candidates[i];
    const bool keep =
        c.has_hypothesis || (best_inliers >= static_cast<std::size_t>(options_.geometry.min_inliers) &&
                             c.inliers >= static_cast<std::size_t>(options_.lookalike_min_inliers) &&
                             2 * c.inliers >= best_inliers);
    return !keep;
  });
  for (const VerifiedCandidate& c : diagnostics.candidates)
    diagnostics.skipped_no_hypothesis += !c.has_hypothesis;
  diagnostics.ransac_ms = MsSince(ransac_start);
  const auto verify_start = std::chrono::steady_clock::now();
  const std::size_t searched =
      std::min(with_hypothesis.size(), static_cast<std::size_t>(options_.max_verified));
  for (std::size_t k = 0; k < searched; ++k) {
    const std::size_t i = with_hypothesis[k];
    Verify(*entries[i], points_sensor, false, T_grid_sensor_guess[i], &diagnostics.candidates[i]);
  }
  // Corroboration only once every search has run: the fallback may find a pose that scores higher.
  const bool fallback = options_.whole_submap_candidates > 0;
  Decide(&result, !fallback);
  if (result.status == RelocalisationStatus::kNotFound && fallback) {
    SearchWholeSubmaps(query_map, T_local_sensor, points_sensor, entries, &result);
    result.submap_id = -1;  // decided afresh over every candidate
    result.score = result.confidence = 0.0;
    Decide(&result, true);
  }
  diagnostics.verify_ms = MsSince(verify_start);
  diagnostics.total_ms = MsSince(start);
  return result;
}

RelocalisationResult Relocaliser::RelocaliseBruteForce(std::span<const Eigen::Vector2d> points_sensor) const {
  const auto start = std::chrono::steady_clock::now();
  RelocalisationResult result;
  for (const auto& entry : entries_) {
    result.diagnostics.candidates.push_back({});
    result.diagnostics.candidates.back().submap_id = entry->submap->id();
    Verify(*entry, points_sensor, true, Pose2D(), &result.diagnostics.candidates.back());
  }
  result.diagnostics.verify_ms = MsSince(start);
  Decide(&result, true);
  result.diagnostics.total_ms = MsSince(start);
  return result;
}

}  // namespace wsdf
