#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/relocalisation/orb_descriptor.h"

namespace wsdf {

struct GeometricVerificationOptions {
  /// Descriptor matching: a query descriptor is matched to its nearest candidate descriptor (Hamming) when
  /// that is at most `max_hamming` bits away and nearer than `ratio` × the second nearest (Lowe's test).
  int max_hamming = 80;
  double ratio = 0.9;
  /// RANSAC of a 2D rigid transform from pairs of matches: at most this many pairs are drawn (all pairs when
  /// there are fewer: up to 100 matches), with a fixed seed so that a query always gives the same answer.
  /// Few inliers among many matches on CSAIL (often under 10 %): 300 samples missed most right transforms.
  int ransac_iterations = 5000;
  std::uint32_t seed = 20261215;
  /// A match is an inlier when the transformed query keypoint lies this close to its candidate keypoint.
  double inlier_radius_m = 0.3;
  /// A hypothesis needs at least this many inliers (5 rather than 6 since BENCHMARKS §13.1: with 800
  /// features, more right hypotheses reach branch and bound, which rejects the wrong ones).
  int min_inliers = 5;

  std::string Validate() const;
};

/// Keypoints (metres, in one map's frame) with their descriptors: a view of SubmapFeatures.
struct KeypointSet {
  std::span<const Eigen::Vector2d> keypoints_m;
  std::span<const OrbDescriptor> descriptors;
};

/// What RANSAC found: `T_target_source` maps source (query) keypoints onto target (candidate) keypoints.
struct GeometricHypothesis {
  bool found = false;  ///< At least `min_inliers` inliers.
  Pose2D T_target_source;
  std::size_t matches = 0;  ///< Descriptor matches that passed the ratio test.
  std::size_t inliers = 0;  ///< Of the best hypothesis (also reported when below min_inliers).
};

/// Geometric verification of a bag-of-words candidate (what DBoW2 + ORB-SLAM2 do before any dense match):
/// the query's ORB keypoints are matched to the candidate's by descriptor, a 2D rigid transform is fitted to
/// them by RANSAC (two matches per sample, the distance between the two keypoints must agree in both maps),
/// and the best hypothesis is refined by least squares over its inliers. Both keypoint sets are in metres,
/// so the transform needs no scale. Pure computation; const and thread-safe.
class GeometricVerifier {
 public:
  explicit GeometricVerifier(const GeometricVerificationOptions& options);

  GeometricHypothesis Estimate(const KeypointSet& source, const KeypointSet& target) const;
  const GeometricVerificationOptions& options() const { return options_; }

 private:
  GeometricVerificationOptions options_;
};

}  // namespace wsdf
