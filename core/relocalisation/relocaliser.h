#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/matching/branch_and_bound_scan_matcher.h"
#include "core/matching/probability_grid.h"
#include "core/relocalisation/bow_database.h"
#include "core/relocalisation/geometric_verifier.h"
#include "core/relocalisation/submap_feature_extractor.h"
#include "core/relocalisation/vocabulary.h"
#include "core/relocalisation/wall_direction_histogram.h"
#include "core/submaps/submap.h"

namespace wsdf {

struct RelocaliserOptions {
  SubmapFeatureOptions features;
  /// A query map with fewer features than this is not looked up (not found): it has too little structure
  /// (a corridor, an open space) to tell places apart. Measured (BENCHMARKS §13.5): the wrong poses that
  /// were accepted for other buildings' queries had 16-33 features; every query of a log's own places 68 or
  /// more.
  int min_query_features = 50;
  /// Database candidates looked at per query (the highest bag-of-words scores).
  int top_k = 10;
  /// Geometric verification (on by default): each of the top-k candidates gets a RANSAC rigid transform
  /// from the query's keypoints to its own (GeometricVerifier); candidates without one are skipped, the
  /// others are ranked by their number of inliers and the best `max_verified` are searched by branch and
  /// bound only in a small window (±hypothesis_window_m, ±hypothesis_window_rad) around the hypothesis.
  /// Off: every top-k candidate is searched over its whole area at every rotation (MatchFullWindow).
  bool geometric_verification = true;
  GeometricVerificationOptions geometry;
  int max_verified = 8;
  /// ... and so is a candidate with fewer than min_inliers but at least this many and half the best's: a
  /// look-alike of the best place (identical rooms) must be searched, or the ambiguity would go unseen.
  int lookalike_min_inliers = 4;
  double hypothesis_window_m = 1.0;
  double hypothesis_window_rad = 0.17453292519943295;  // 10°
  /// Branch and bound (its window fields are replaced by the hypothesis window), then refinement with the
  /// submap's own matcher (LM on its WSDF or GN on its occupancy grid, as the back-end refines loop
  /// closures).
  BranchAndBoundOptions verification = DefaultVerificationOptions();
  bool refine = true;
  double max_refinement_correction_m = 0.3;
  /// When nothing is accepted (and the answer is not ambiguous) — the image features of the query and of
  /// the right submap may share too few corners — the best `whole_submap_candidates` of the bag of words are
  /// searched by branch and bound over their whole area, but only at the rotations that the directions of
  /// the walls propose (WallDirectionHistogram: `whole_submap_rotations` peaks, each also turned by 180°,
  /// ±whole_submap_window_rad): a tenth of the rotations of a full search. 0: off.
  int whole_submap_candidates = 3;
  int whole_submap_rotations = 2;
  double whole_submap_window_rad = 0.06981317007977318;  // 4°
  /// A pose found so is accepted only at this score (or accept_score, if higher): on CSAIL the right ones
  /// scored 0.54-0.73, and a wrong intel one 0.521 (BENCHMARKS §13.2).
  double whole_submap_accept_score = 0.55;
  /// A verified match is accepted at this branch-and-bound score (mean probability) or above. Measured
  /// (BENCHMARKS §13): on CSAIL right RANSAC hypotheses score 0.31-0.74, wrong ones <= 0.39; but on aces two
  /// wrong corridor matches scored 0.47, hence 0.5 (CSAIL success 61.4 % at 0.5 against 68.4 % at 0.45).
  /// With 800 features and 8 searched candidates (§13.1) the wrong matches that passed scored 0.509-0.535
  /// (one on intel, 1.07 m / 5.9° off), hence 0.52.
  double accept_score = 0.52;
  /// Two accepted matches at distinct poses (farther apart than these) whose scores differ by less than the
  /// margin make the result ambiguous: the robot must move; no guess is returned.
  double ambiguity_margin = 0.03;
  double distinct_translation_m = 1.0;
  double distinct_rotation_rad = 0.17453292519943295;  // 10°
  /// Corroboration: when no match reaches its accept score, a pose is still accepted where two candidates
  /// (two submaps) put the sensor — within corroboration_translation_m and corroboration_rotation_rad of
  /// each other — the better of them scoring at least corroboration_min_score (the other one found, i.e.
  /// at verification.min_score), unless a distinct pose scores within the ambiguity margin of it (then:
  /// ambiguous). Measured (BENCHMARKS §13.5): every CSAIL query below 0.52 had a right candidate, and in 9
  /// of 13 two submaps agreed on it with the better at 0.48 or more; wrong agreeing pairs scored up to 0.511
  /// with queries below min_query_features and up to 0.466 above it. 0: off.
  double corroboration_min_score = 0.48;
  double corroboration_translation_m = 0.3;
  double corroboration_rotation_rad = 0.05235987755982988;  // 3°

  /// Points up to 15 m (fewer rotations for a full-window search), min score 0.4 (below accept_score, so
  /// that a look-alike's score is seen by the ambiguity rule).
  static BranchAndBoundOptions DefaultVerificationOptions();
  std::string Validate() const;
};

/// What the database knows of a submap: its features and their bag-of-words vector.
struct SubmapAppearance {
  SubmapFeatures features;
  BowVector bow;
};

enum class RelocalisationStatus { kAccepted, kAmbiguous, kNotFound };
std::string_view ToString(RelocalisationStatus status);

/// One verified database candidate.
struct VerifiedCandidate {
  int submap_id = 0;
  double bow_score = 0.0;              ///< L1 bag-of-words score (0 for brute force).
  std::size_t descriptor_matches = 0;  ///< Geometric verification: matches that passed the ratio test ...
  std::size_t inliers = 0;             ///< ... and the inliers of the best RANSAC hypothesis.
  bool has_hypothesis = false;         ///< RANSAC reached min_inliers.
  Pose2D T_global_sensor_hypothesis;   ///< RANSAC's pose (meaningful when has_hypothesis).
  bool searched = false;               ///< Branch and bound ran on this candidate.
  bool whole_submap = false;           ///< ... over the whole submap at the walls' rotations (the fallback).
  bool whole_submap_pose = false;      ///< The pose is the fallback's (it scored higher than the window's).
  bool found = false;                  ///< Branch and bound reached its min_score.
  double match_score = 0.0;            ///< Branch-and-bound score at the pose.
  Pose2D T_global_sensor;              ///< Refined pose (meaningful when found).
  double verify_ms = 0.0;
};

struct RelocalisationDiagnostics {
  std::size_t query_features = 0;
  bool too_few_features = false;              ///< Below min_query_features: not looked up.
  std::vector<VerifiedCandidate> candidates;  ///< In database order (best bag-of-words score first).
  std::size_t skipped_no_hypothesis = 0;      ///< Candidates below min_inliers (look-alikes incl.).
  double extract_ms = 0.0;                    ///< Features of the query map.
  double bow_ms = 0.0;                        ///< Bag of words + database query.
  double ransac_ms = 0.0;                     ///< Descriptor matching + RANSAC of all candidates.
  double verify_ms = 0.0;                     ///< All branch-and-bound searches and refinements.
  std::size_t whole_submap_searches = 0;      ///< Candidates searched by the fallback ...
  double whole_submap_ms = 0.0;               ///< ... and its time (included in verify_ms).
  double total_ms = 0.0;
};

struct RelocalisationResult {
  RelocalisationStatus status = RelocalisationStatus::kNotFound;
  Pose2D T_global_sensor;  ///< Meaningful only when accepted.
  int submap_id = -1;
  /// Accepted below the accept score because this other submap found the same pose (−1: not so).
  int corroborating_submap_id = -1;
  double score = 0.0;  ///< Best match score.
  /// In [0, 1]: best score × min(1, (best − best distinct other) / (4 · ambiguity_margin)); 0 if not found.
  double confidence = 0.0;
  RelocalisationDiagnostics diagnostics;
};

/// Relocalisation without a prior (the paper's bag-of-words place recognition): each finished submap of the
/// map is rendered, its ORB features are turned into a tf-idf bag of words and stored in a BowDatabase. A
/// query — a local map built from the last seconds of scans by a fresh front-end (QueryMapBuilder) — is
/// looked up; the top-k submaps get a RANSAC hypothesis from the query's features, the best by inliers are
/// searched by branch and bound in a small window around it and refined; when none is accepted, the best
/// bag-of-words candidates are searched whole at the rotations of the walls' direction histograms. The best
/// accepted match wins unless another distinct pose scores within the margin (ambiguous); below the accept
/// score, a pose that two submaps agree on is accepted (corroboration).
/// Pure computation. AddSubmap is not thread-safe; Relocalise is const and thread-safe.
class Relocaliser {
 public:
  Relocaliser(std::shared_ptr<const Vocabulary> vocabulary, const RelocaliserOptions& options);
  ~Relocaliser();
  Relocaliser(const Relocaliser&) = delete;
  Relocaliser& operator=(const Relocaliser&) = delete;

  /// Adds a finished submap whose grid (local) frame sits at `T_global_grid`: its features are extracted
  /// and turned into a bag of words (Describe). Its branch-and-bound precomputation is built when the
  /// submap is first verified. Returns its feature count.
  std::size_t AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid);
  /// The same with a description made before: by Describe() with these options and this vocabulary (as a
  /// saved map keeps it), so that the features need not be extracted again.
  std::size_t AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid,
                        SubmapAppearance appearance);
  /// The features of a submap's probability grid and their bag of words.
  SubmapAppearance Describe(const Submap& submap) const;
  /// The same for a probability grid made already (ProbabilityGrid::FromOccupancyGrid of a submap's grid).
  SubmapAppearance Describe(const ProbabilityGrid& grid) const;

  /// `query_map`: the local map for the features; `T_local_sensor`: the pose in it of the sensor whose global
  /// pose is wanted; `points_sensor`: points in that sensor's frame (typically the local map's points seen
  /// from its last scan).
  RelocalisationResult Relocalise(const ProbabilityGrid& query_map, const Pose2D& T_local_sensor,
                                  std::span<const Eigen::Vector2d> points_sensor) const;
  /// The same for a query described before (by Describe(), or as Describe() does for `query_map`).
  RelocalisationResult Relocalise(const SubmapAppearance& query_appearance, const ProbabilityGrid& query_map,
                                  const Pose2D& T_local_sensor,
                                  std::span<const Eigen::Vector2d> points_sensor) const;
  /// Moves an added submap's grid frame (a map whose pose graph was optimised again); false if no submap
  /// of that id was added. Not thread-safe.
  bool SetSubmapPose(int submap_id, const Pose2D& T_global_grid);
  /// Cartographer's way, for comparison: full-window branch and bound over every submap, same decision.
  RelocalisationResult RelocaliseBruteForce(std::span<const Eigen::Vector2d> points_sensor) const;

  std::size_t num_submaps() const { return entries_.size(); }
  const RelocaliserOptions& options() const { return options_; }
  const Vocabulary& vocabulary() const { return *vocabulary_; }
  /// Vocabulary::Id() and SubmapFeatureOptions::Id() of what Describe uses (computed once).
  const std::string& vocabulary_id() const { return vocabulary_id_; }
  const std::string& features_id() const { return features_id_; }

 private:
  struct Entry;
  const Entry* FindEntry(int submap_id) const;
  /// Branch and bound (full window, or around `T_grid_sensor_guess`) and refinement into `candidate`.
  void Verify(const Entry& entry, std::span<const Eigen::Vector2d> points_sensor, bool full_window,
              const Pose2D& T_grid_sensor_guess, VerifiedCandidate* candidate) const;
  /// The best found candidate is accepted, ambiguous or not found; `corroborate`: if not found, try
  /// DecideCorroborated.
  void Decide(RelocalisationResult* result, bool corroborate) const;
  /// Decide's second chance: the best-scoring pose that another candidate corroborates.
  void DecideCorroborated(RelocalisationResult* result) const;
  /// The result's score, submap and confidence from the best candidate and the best distinct score.
  void SetBest(const VerifiedCandidate& best, double second, RelocalisationResult* result) const;
  /// The best score among found candidates at a pose distinct from `of`'s (0 if none).
  double BestDistinctScore(const std::vector<VerifiedCandidate>& candidates,
                           const VerifiedCandidate& of) const;
  /// The fallback when nothing was accepted: whole-submap searches at the walls' rotations.
  void SearchWholeSubmaps(const ProbabilityGrid& query_map, const Pose2D& T_local_sensor,
                          std::span<const Eigen::Vector2d> points_sensor,
                          const std::vector<const Entry*>& entries, RelocalisationResult* result) const;
  /// Refines a branch-and-bound pose with the submap's matcher into `candidate`.
  void Refine(const Entry& entry, std::span<const Eigen::Vector2d> points_sensor,
              const BranchAndBoundResult& coarse, VerifiedCandidate* candidate) const;

  std::shared_ptr<const Vocabulary> vocabulary_;
  RelocaliserOptions options_;
  std::string vocabulary_id_;
  std::string features_id_;
  SubmapFeatureExtractor extractor_;
  GeometricVerifier verifier_;
  BowDatabase database_;
  std::vector<std::unique_ptr<Entry>> entries_;  // by database entry
};

}  // namespace wsdf
