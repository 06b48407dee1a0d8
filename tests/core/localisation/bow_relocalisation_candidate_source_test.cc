#include "core/localisation/bow_relocalisation_candidate_source.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/localisation/localiser.h"
#include "tests/core/relocalisation/relocalisation_test_world.h"

namespace wsdf {
namespace {

constexpr double kSpacingM = 40.0;
constexpr int kRooms = 4;

struct TestMap {
  SlamState state;
  std::shared_ptr<const Vocabulary> vocabulary;
};

// One frozen submap per room (grid frame = world frame), the vocabulary trained on them (a closed world).
const TestMap& Map() {
  static const TestMap map = [] {
    TestMap m;
    const testing::SyntheticWorld world = testing::DistinctRooms(kRooms, kSpacingM);
    std::vector<std::vector<OrbDescriptor>> documents;
    const SubmapFeatureExtractor extractor{SubmapFeatureOptions{}};
    for (int r = 0; r < kRooms; ++r) {
      auto submap = testing::SubmapFromScans(
          world, r, testing::PosesInRoom(Eigen::Vector2d(r * kSpacingM + 4.0, 3.0), 8, 0.1 * r));
      documents.push_back(extractor.Extract(ProbabilityGrid::FromOccupancyGrid(submap->grid())).descriptors);
      SlamStateSubmap saved;
      saved.T_global_submap = submap->T_local_submap();  // so that T_global_grid() is the identity
      saved.submap = std::move(submap);
      m.state.submaps.push_back(std::move(saved));
    }
    VocabularyOptions options;
    options.branching = 8;
    options.depth = 3;
    m.vocabulary = std::make_shared<Vocabulary>(Vocabulary::Train(documents, options));
    return m;
  }();
  return map;
}

// The robot's path in room `r`: a slow arc from a start pose.
Pose2D PathPose(int r, int i) {
  return Pose2D(r * kSpacingM + 3.0, 2.5, 0.6 + 0.3 * r) * Pose2D(0.06 * i, 0.0, 0.02 * i);
}

LaserScan ScanAt(const Pose2D& pose, int k) {
  static const testing::SyntheticWorld world = testing::DistinctRooms(kRooms, kSpacingM);
  LaserScan scan = world.Scan(pose);
  scan.stamp = SensorTimeFromSeconds(10.0 + 0.2 * k);
  return scan;
}

TEST(BowRelocalisationCandidateSource, ProposesTheVerifiedPoseOfAPlaceFarFromTheLastOne) {
  BowRelocalisationCandidateSource source(Map().state, Map().vocabulary, BowRelocalisationOptions{});
  EXPECT_TRUE(source.Candidates(Map().state, {}, std::nullopt).empty());  // nothing observed yet
  for (int i = 0; i < 8; ++i) source.Observe(ScanAt(PathPose(2, i), i), std::nullopt);
  const std::vector<RelocalisationCandidate> candidates =
      source.Candidates(Map().state, {}, Pose2D(0.0, 0.0, 0.0));  // the hint (room 0) is ignored
  ASSERT_EQ(candidates.size(), 1u) << ToString(source.last_result().status);
  EXPECT_EQ(candidates[0].submap_index, 2u);
  EXPECT_TRUE(candidates[0].verified);
  ASSERT_TRUE(candidates[0].T_global_base_guess.has_value());
  const Pose2D error = PathPose(2, 7).inverse() * *candidates[0].T_global_base_guess;
  EXPECT_LT(error.translation().norm(), 0.1);
  EXPECT_LT(std::abs(error.yaw()), 2.0 * std::numbers::pi / 180.0);
  EXPECT_GT(source.last_result().confidence, 0.5);
}

TEST(BowRelocalisationCandidateSource, AKidnappedLocaliserFindsItselfInAnotherRoom) {
  auto source = std::make_unique<BowRelocalisationCandidateSource>(Map().state, Map().vocabulary,
                                                                   BowRelocalisationOptions{});
  const BowRelocalisationCandidateSource* bow = source.get();
  Localiser localiser(Map().state, LocaliserOptions{}, std::move(source));
  localiser.set_pose(PathPose(0, 0));
  int k = 0;
  for (int i = 0; i < 10; ++i, ++k) {
    const LocalisationResult result = localiser.AddScan(ScanAt(PathPose(0, i), k), std::nullopt);
    ASSERT_EQ(result.status, LocalisationStatus::kTracking) << "scan " << i;
  }
  // Carried 120 m away (far beyond the nearby-submaps search): lost, then relocalised by appearance.
  int lost_at = -1, back_at = -1;
  for (int i = 0; i < 20 && back_at < 0; ++i, ++k) {
    const LocalisationResult result = localiser.AddScan(ScanAt(PathPose(3, i), k), std::nullopt);
    if (result.status == LocalisationStatus::kLost && lost_at < 0) lost_at = i;
    if (lost_at >= 0 && result.status == LocalisationStatus::kTracking) {
      back_at = i;
      const Pose2D error = PathPose(3, i).inverse() * result.T_global_base;
      EXPECT_LT(error.translation().norm(), 0.1);
      EXPECT_EQ(result.submap_id, 3);
    }
  }
  EXPECT_GE(lost_at, 0);
  ASSERT_GE(back_at, 0) << "never back on track; last answer " << ToString(bow->last_result().status);
  EXPECT_LE(back_at, 10);  // lost after 3, a query of the last 3 scans, 3 scans of confirmation
  EXPECT_EQ(localiser.stats().relocalisations, 1u);
  EXPECT_EQ(localiser.stats().relocalisations_dropped, 0u);
}

}  // namespace
}  // namespace wsdf
