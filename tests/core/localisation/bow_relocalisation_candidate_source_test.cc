#include "core/localisation/bow_relocalisation_candidate_source.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/localisation/localiser.h"
#include "tests/core/localisation/distinct_rooms_map.h"

namespace wsdf {
namespace {

using testing::kRooms;
using testing::kSpacingM;

const testing::TestMap& Map() { return testing::DistinctRoomsMap(); }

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
