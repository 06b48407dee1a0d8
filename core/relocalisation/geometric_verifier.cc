#include "core/relocalisation/geometric_verifier.h"

#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "core/common/se2_alignment.h"

namespace wsdf {
namespace {

struct MatchPair {
  std::size_t source;
  std::size_t target;
};

std::vector<MatchPair> MatchDescriptors(const KeypointSet& source, const KeypointSet& target,
                                        const GeometricVerificationOptions& options) {
  std::vector<MatchPair> matches;
  for (std::size_t i = 0; i < source.descriptors.size(); ++i) {
    int best = std::numeric_limits<int>::max(), second = std::numeric_limits<int>::max();
    std::size_t best_j = 0;
    for (std::size_t j = 0; j < target.descriptors.size(); ++j) {
      const int d = HammingDistance(source.descriptors[i], target.descriptors[j]);
      if (d < best) {
        second = best;
        best = d;
        best_j = j;
      } else if (d < second) {
        second = d;
      }
    }
    if (best > options.max_hamming) continue;
    if (second != std::numeric_limits<int>::max() &&
        static_cast<double>(best) >= options.ratio * static_cast<double>(second))
      continue;
    matches.push_back({i, best_j});
  }
  return matches;
}

// The matches (indices into the side-by-side matched keypoints) that T_target_source maps within the radius.
std::vector<std::size_t> Inliers(const std::vector<Eigen::Vector2d>& source_m,
                                 const std::vector<Eigen::Vector2d>& target_m, const Pose2D& T_target_source,
                                 double radius2) {
  std::vector<std::size_t> inliers;
  for (std::size_t k = 0; k < source_m.size(); ++k)
    if ((T_target_source * source_m[k] - target_m[k]).squaredNorm() <= radius2) inliers.push_back(k);
  return inliers;
}

// The least-squares rigid transform of the matches `indices` (AlignPointSets).
Pose2D FitRigid(const std::vector<Eigen::Vector2d>& source_m, const std::vector<Eigen::Vector2d>& target_m,
                const std::vector<std::size_t>& indices) {
  std::vector<Eigen::Vector2d> source, target;
  source.reserve(indices.size());
  target.reserve(indices.size());
  for (const std::size_t k : indices) {
    source.push_back(source_m[k]);
    target.push_back(target_m[k]);
  }
  return AlignPointSets(source, target);
}

// The same count without building the list (the RANSAC loop's inner step).
std::size_t CountInliers(const std::vector<Eigen::Vector2d>& source_m,
                         const std::vector<Eigen::Vector2d>& target_m, const Pose2D& T_target_source,
                         double radius2) {
  const Eigen::Matrix2d R = T_target_source.rotation();
  const Eigen::Vector2d t = T_target_source.translation();
  std::size_t count = 0;
  for (std::size_t k = 0; k < source_m.size(); ++k)
    count += (R * source_m[k] + t - target_m[k]).squaredNorm() <= radius2;
  return count;
}

}  // namespace

std::string GeometricVerificationOptions::Validate() const {
  if (max_hamming < 0 || max_hamming > 256) return "max_hamming must be in [0, 256]";
  if (!(ratio > 0.0 && ratio <= 1.0)) return "ratio must be in (0, 1]";
  if (ransac_iterations < 1) return "ransac_iterations must be >= 1";
  if (!(inlier_radius_m > 0.0)) return "inlier_radius_m must be > 0";
  if (min_inliers < 2) return "min_inliers must be >= 2";
  return {};
}

GeometricVerifier::GeometricVerifier(const GeometricVerificationOptions& options) : options_(options) {
  assert(options_.Validate().empty());
}

GeometricHypothesis GeometricVerifier::Estimate(const KeypointSet& source, const KeypointSet& target) const {
  assert(source.keypoints_m.size() == source.descriptors.size());
  assert(target.keypoints_m.size() == target.descriptors.size());
  GeometricHypothesis hypothesis;
  const std::vector<MatchPair> matches = MatchDescriptors(source, target, options_);
  hypothesis.matches = matches.size();
  if (matches.size() < 2) return hypothesis;
  const std::size_t n = matches.size();
  const std::size_t all_pairs = n * (n - 1) / 2;
  const auto iterations = static_cast<std::size_t>(options_.ransac_iterations);
  const bool exhaustive = all_pairs <= iterations;
  std::mt19937 rng(options_.seed);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  // The matched keypoints side by side, so that the loop reads them in order.
  std::vector<Eigen::Vector2d> source_m, target_m;
  for (const MatchPair& m : matches) {
    source_m.push_back(source.keypoints_m[m.source]);
    target_m.push_back(target.keypoints_m[m.target]);
  }
  const double radius2 = options_.inlier_radius_m * options_.inlier_radius_m;
  std::size_t best_count = 0;
  Pose2D best_T;
  std::size_t a = 0, b = 1;  // the exhaustive enumeration's current pair
  for (std::size_t it = 0; it < std::min(all_pairs, iterations); ++it) {
    std::size_t i = a, j = b;
    if (exhaustive) {
      if (++b == n) b = ++a + 1;
    } else {
      i = pick(rng);
      j = pick(rng);
      if (i == j) continue;
    }
    const double d_source = (source_m[i] - source_m[j]).norm();
    const double d_target = (target_m[i] - target_m[j]).norm();
    // Rigid: the two keypoints must be as far apart in both maps, and far enough to fix the rotation.
    if (std::abs(d_source - d_target) > 2.0 * options_.inlier_radius_m ||
        d_source < 4.0 * options_.inlier_radius_m)
      continue;
    const std::array<Eigen::Vector2d, 2> sample_source{source_m[i], source_m[j]};
    const std::array<Eigen::Vector2d, 2> sample_target{target_m[i], target_m[j]};
    const Pose2D T = AlignPointSets(sample_source, sample_target);
    const std::size_t count = CountInliers(source_m, target_m, T, radius2);
    if (count > best_count) {
      best_count = count;
      best_T = T;
    }
  }
  std::vector<std::size_t> best_inliers =
      best_count >= 2 ? Inliers(source_m, target_m, best_T, radius2) : std::vector<std::size_t>{};
  if (best_inliers.size() < 2) return hypothesis;
  // Refit on the inliers, then once more on the inliers of the refit.
  Pose2D T = FitRigid(source_m, target_m, best_inliers);
  std::vector<std::size_t> refit = Inliers(source_m, target_m, T, radius2);
  if (refit.size() >= best_inliers.size()) {
    best_inliers = std::move(refit);
    T = FitRigid(source_m, target_m, best_inliers);
  }
  hypothesis.T_target_source = T;
  hypothesis.inliers = best_inliers.size();
  hypothesis.found = best_inliers.size() >= static_cast<std::size_t>(options_.min_inliers);
  return hypothesis;
}

}  // namespace wsdf
