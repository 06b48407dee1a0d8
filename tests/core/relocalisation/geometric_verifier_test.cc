#include "core/relocalisation/geometric_verifier.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

struct Features {
  std::vector<Eigen::Vector2d> keypoints_m;
  std::vector<OrbDescriptor> descriptors;
  KeypointSet view() const { return {keypoints_m, descriptors}; }
};

OrbDescriptor RandomDescriptor(std::mt19937& rng) {
  OrbDescriptor d;
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& b : d) b = static_cast<std::uint8_t>(byte(rng));
  return d;
}

// Flips `bits` distinct bits of a descriptor (a re-detection of the same corner).
OrbDescriptor Perturb(OrbDescriptor d, int bits, std::mt19937& rng) {
  std::uniform_int_distribution<int> bit(0, 255);
  for (int i = 0; i < bits; ++i) {
    const int b = bit(rng);
    d[static_cast<std::size_t>(b / 8)] =
        static_cast<std::uint8_t>(d[static_cast<std::size_t>(b / 8)] ^ (1u << (b % 8)));
  }
  return d;
}

// A target map of `n` keypoints; the source sees `shared` of them through `T_target_source` (with position
// noise and a few flipped bits) plus `clutter` keypoints of its own.
void MakeScene(const Pose2D& T_target_source, int n, int shared, int clutter, Features* source,
               Features* target) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 12.0);
  std::normal_distribution<double> noise(0.0, 0.03);
  for (int i = 0; i < n; ++i) {
    target->keypoints_m.emplace_back(coord(rng), coord(rng));
    target->descriptors.push_back(RandomDescriptor(rng));
  }
  const Pose2D T_source_target = T_target_source.inverse();
  for (int i = 0; i < shared; ++i) {
    const auto k = static_cast<std::size_t>(i);
    source->keypoints_m.push_back(T_source_target * target->keypoints_m[k] +
                                  Eigen::Vector2d(noise(rng), noise(rng)));
    source->descriptors.push_back(Perturb(target->descriptors[k], 20, rng));
  }
  for (int i = 0; i < clutter; ++i) {
    source->keypoints_m.emplace_back(coord(rng), coord(rng));
    source->descriptors.push_back(RandomDescriptor(rng));
  }
}

TEST(GeometricVerifier, RecoversTheRigidTransformDespiteClutter) {
  const Pose2D T_target_source(3.5, -2.0, 2.3);
  Features source, target;
  MakeScene(T_target_source, 200, 40, 60, &source, &target);
  const GeometricVerifier verifier{GeometricVerificationOptions{}};
  const GeometricHypothesis h = verifier.Estimate(source.view(), target.view());
  ASSERT_TRUE(h.found);
  EXPECT_GE(h.inliers, 35u);
  EXPECT_LE(h.inliers, h.matches);
  const Pose2D error = T_target_source.inverse() * h.T_target_source;
  EXPECT_LT(error.translation().norm(), 0.05);
  EXPECT_LT(std::abs(error.yaw()), 0.01);
}

TEST(GeometricVerifier, IsDeterministic) {
  Features source, target;
  MakeScene(Pose2D(-1.0, 4.0, -0.7), 300, 25, 200, &source, &target);
  GeometricVerificationOptions options;
  options.ransac_iterations = 50;  // fewer than the pairs: the sampled path
  const GeometricVerifier verifier(options);
  const GeometricHypothesis a = verifier.Estimate(source.view(), target.view());
  const GeometricHypothesis b = verifier.Estimate(source.view(), target.view());
  EXPECT_EQ(a.found, b.found);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.T_target_source.x(), b.T_target_source.x());
  EXPECT_EQ(a.T_target_source.yaw(), b.T_target_source.yaw());
}

TEST(GeometricVerifier, UnrelatedMapsGiveNoHypothesis) {
  Features source, target;
  MakeScene(Pose2D(), 200, 0, 200, &source, &target);
  const GeometricVerifier verifier{GeometricVerificationOptions{}};
  const GeometricHypothesis h = verifier.Estimate(source.view(), target.view());
  EXPECT_FALSE(h.found) << h.inliers << " inliers of " << h.matches << " matches";
}

TEST(GeometricVerifier, TooFewMatchesGiveNoHypothesis) {
  Features source, target;
  MakeScene(Pose2D(1.0, 1.0, 0.3), 50, 1, 0, &source, &target);
  const GeometricVerifier verifier{GeometricVerificationOptions{}};
  EXPECT_FALSE(verifier.Estimate(source.view(), target.view()).found);
  EXPECT_FALSE(verifier.Estimate(KeypointSet{}, target.view()).found);
}

}  // namespace
}  // namespace wsdf
