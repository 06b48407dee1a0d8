#include "core/relocalisation/geometric_verifier.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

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

// Least-squares rigid transform (2D Kabsch) mapping source points onto target points.
Pose2D FitRigid(const KeypointSet& source, const KeypointSet& target, const std::vector<MatchPair>& pairs) {
  Eigen::Vector2d mean_s = Eigen::Vector2d::Zero(), mean_t = Eigen::Vector2d::Zero();
  for (const MatchPair& p : pairs) {
    mean_s += source.keypoints_m[p.source];
    mean_t += target.keypoints_m[p.target];
  }
  mean_s /= static_cast<double>(pairs.size());
  mean_t /= static_cast<double>(pairs.size());
  double sxx = 0.0, sxy = 0.0;  // Σ (s · t) and Σ (s × t) of the centred points
  for (const MatchPair& p : pairs) {
    const Eigen::Vector2d s = source.keypoints_m[p.source] - mean_s;
    const Eigen::Vector2d t = target.keypoints_m[p.target] - mean_t;
    sxx += s.dot(t);
    sxy += s.x() * t.y() - s.y() * t.x();
  }
  const double yaw = std::atan2(sxy, sxx);
  const Pose2D rotation(0.0, 0.0, yaw);
  return Pose2D(mean_t - rotation.rotation() * mean_s, yaw);
}

std::vector<MatchPair> Inliers(const KeypointSet& source, const KeypointSet& target,
                               const std::vector<MatchPair>& matches, const Pose2D& T_target_source,
                               double radius_m) {
  std::vector<MatchPair> inliers;
  const double radius2 = radius_m * radius_m;
  for (const MatchPair& m : matches) {
    const Eigen::Vector2d residual =
        T_target_source * source.keypoints_m[m.source] - target.keypoints_m[m.target];
    if (residual.squaredNorm() <= radius2) inliers.push_back(m);
  }
  return inliers;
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
    const Pose2D T = FitRigid(source, target, {matches[i], matches[j]});
    const std::size_t count = CountInliers(source_m, target_m, T, radius2);
    if (count > best_count) {
      best_count = count;
      best_T = T;
    }
  }
  std::vector<MatchPair> best_inliers =
      best_count >= 2 ? Inliers(source, target, matches, best_T, options_.inlier_radius_m)
                      : std::vector<MatchPair>{};
  if (best_inliers.size() < 2) return hypothesis;
  // Refit on the inliers, then once more on the inliers of the refit.
  Pose2D T = FitRigid(source, target, best_inliers);
  std::vector<MatchPair> refit = Inliers(source, target, matches, T, options_.inlier_radius_m);
  if (refit.size() >= best_inliers.size()) {
    best_inliers = std::move(refit);
    T = FitRigid(source, target, best_inliers);
  }
  hypothesis.T_target_source = T;
  hypothesis.inliers = best_inliers.size();
  hypothesis.found = best_inliers.size() >= static_cast<std::size_t>(options_.min_inliers);
  return hypothesis;
}

}  // namespace wsdf
