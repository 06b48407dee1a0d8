#include "core/relocalisation/relocaliser.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "core/relocalisation/query_map_builder.h"
#include "core/relocalisation/relocalisation_consistency_check.h"
#include "tests/core/relocalisation/relocalisation_test_world.h"

namespace wsdf {
namespace {

constexpr double kSpacingM = 40.0;

using TestMap = testing::RoomSubmaps;

TestMap BuildMap(const testing::SyntheticWorld& world, int rooms) {
  return testing::BuildRoomSubmaps(world, rooms, kSpacingM);
}

QueryMap Query(const testing::SyntheticWorld& world, const Pose2D& start) {
  QueryMapOptions options;
  const QueryMapBuilder builder(options);
  const auto scans = testing::QueryScans(world, start, 12);
  return builder.Build(scans);
}

Pose2D LastPose(const Pose2D& start) { return start * Pose2D(0.08 * 11, 0.0, 0.02 * 11); }

TEST(SubmapFeatureExtractor, FindsCornersInMetresInTheGridFrame) {
  const testing::SyntheticWorld world = testing::DistinctRooms(1, kSpacingM);
  const auto submap = testing::SubmapFromScans(world, 0, testing::PosesInRoom({4.0, 3.0}, 8, 0.0));
  const SubmapFeatures features = SubmapFeatureExtractor(SubmapFeatureOptions{})
                                      .Extract(ProbabilityGrid::FromOccupancyGrid(submap->grid()));
  ASSERT_GT(features.descriptors.size(), 20u);
  EXPECT_EQ(features.keypoints_m.size(), features.descriptors.size());
  for (const Eigen::Vector2d& p : features.keypoints_m) {
    EXPECT_GT(p.x(), -3.0);
    EXPECT_LT(p.x(), 14.0);
    EXPECT_GT(p.y(), -3.0);
    EXPECT_LT(p.y(), 12.0);
  }
}

TEST(Relocaliser, LookupAndRansacFindTheRightSubmap) {
  const int rooms = 5;
  const testing::SyntheticWorld world = testing::DistinctRooms(rooms, kSpacingM);
  const TestMap map = BuildMap(world, rooms);
  Relocaliser relocaliser(map.vocabulary, RelocaliserOptions{});
  for (const auto& submap : map.submaps) relocaliser.AddSubmap(submap, Pose2D());
  int most_inliers = 0;
  for (int r = 0; r < rooms; ++r) {
    const Pose2D start(r * kSpacingM + 3.0, 2.5, 0.7 + 0.4 * r);
    const QueryMap query = Query(world, start);
    const RelocalisationResult result =
        relocaliser.Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
    ASSERT_FALSE(result.diagnostics.candidates.empty());
    const VerifiedCandidate* best = &result.diagnostics.candidates.front();
    std::size_t searched = 0;
    for (const VerifiedCandidate& c : result.diagnostics.candidates) {
      if (c.inliers > best->inliers) best = &c;
      searched += c.searched;
    }
    most_inliers += best->submap_id == r;
    EXPECT_LE(searched, static_cast<std::size_t>(RelocaliserOptions{}.max_verified));
    ASSERT_EQ(result.status, RelocalisationStatus::kAccepted) << "room " << r;
    EXPECT_EQ(result.submap_id, r);
    const Pose2D error = LastPose(start).inverse() * result.T_global_sensor;
    EXPECT_LT(error.translation().norm(), 0.1) << "room " << r;
    EXPECT_LT(std::abs(error.yaw()), 2.0 * std::numbers::pi / 180.0) << "room " << r;
    EXPECT_GT(result.confidence, 0.5);
    EXPECT_LE(result.confidence, 1.0);
  }
  // The bag of words ranks few rooms first on these synthetic rooms with the walls-only rendering (1 of 5,
  // measured); RANSAC's inlier count is what ranks the candidates: the right room had the most in 5 of 5.
  EXPECT_GE(most_inliers, 4);
}

TEST(Relocaliser, WithoutAFeatureHypothesisTheWallsRotationsFindTheRoom) {
  const int rooms = 4;
  const testing::SyntheticWorld world = testing::DistinctRooms(rooms, kSpacingM);
  const TestMap map = BuildMap(world, rooms);
  RelocaliserOptions options;
  options.geometry.min_inliers = 100000;  // RANSAC never makes a hypothesis: only the fallback can find it
  options.whole_submap_candidates = rooms;
  Relocaliser with_fallback(map.vocabulary, options);
  options.whole_submap_candidates = 0;
  Relocaliser without(map.vocabulary, options);
  for (const auto& submap : map.submaps) {
    with_fallback.AddSubmap(submap, Pose2D());
    without.AddSubmap(submap, Pose2D());
  }
  const Pose2D start(2 * kSpacingM + 3.0, 2.5, 1.1);
  const QueryMap query = Query(world, start);
  const RelocalisationResult none = without.Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
  EXPECT_EQ(none.status, RelocalisationStatus::kNotFound);
  EXPECT_EQ(none.diagnostics.whole_submap_searches, 0u);
  const RelocalisationResult result =
      with_fallback.Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
  ASSERT_EQ(result.status, RelocalisationStatus::kAccepted) << "score " << result.score;
  EXPECT_EQ(result.submap_id, 2);
  EXPECT_EQ(result.diagnostics.whole_submap_searches, static_cast<std::size_t>(rooms));
  const Pose2D error = LastPose(start).inverse() * result.T_global_sensor;
  EXPECT_LT(error.translation().norm(), 0.1);
  EXPECT_LT(std::abs(error.yaw()), 2.0 * std::numbers::pi / 180.0);
}

TEST(Relocaliser, IdenticalPlacesAreAmbiguousNotAGuess) {
  const testing::SyntheticWorld world = testing::IdenticalRooms(2, kSpacingM);
  const TestMap map = BuildMap(world, 2);
  RelocaliserOptions options;
  options.accept_score = 0.5;  // both rooms match at 0.57 (measured): above it, so only the margin decides
  Relocaliser relocaliser(map.vocabulary, options);
  for (const auto& submap : map.submaps) relocaliser.AddSubmap(submap, Pose2D());
  const QueryMap query = Query(world, Pose2D(3.0, 2.5, 0.4));
  const RelocalisationResult result =
      relocaliser.Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
  EXPECT_EQ(result.status, RelocalisationStatus::kAmbiguous);
  EXPECT_LT(result.confidence, 0.3);
  const RelocalisationResult brute = relocaliser.RelocaliseBruteForce(query.points_sensor);
  EXPECT_EQ(brute.status, RelocalisationStatus::kAmbiguous);
}

TEST(Relocaliser, APlaceNotInTheMapIsNotFound) {
  const testing::SyntheticWorld world = testing::DistinctRooms(4, kSpacingM);
  const TestMap map = BuildMap(world, 3);  // room 3 is not in the map
  Relocaliser relocaliser(map.vocabulary, RelocaliserOptions{});
  for (const auto& submap : map.submaps) relocaliser.AddSubmap(submap, Pose2D());
  const QueryMap query = Query(world, Pose2D(3 * kSpacingM + 3.0, 2.5, 0.2));
  const RelocalisationResult result =
      relocaliser.Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
  EXPECT_NE(result.status, RelocalisationStatus::kAccepted) << "score " << result.score;
}

TEST(RelocalisationConsistencyCheck, ConfirmsOnlyAfterNAgreeingQueries) {
  RelocalisationConsistencyOptions options;
  options.required_agreements = 3;
  RelocalisationConsistencyCheck check(options);
  const Pose2D T_global_local(5.0, -2.0, 0.5);
  auto at = [&](double x) { return Pose2D(x, 1.0, 0.1); };
  EXPECT_FALSE(check.AddAccepted(T_global_local * at(0.0), at(0.0)).has_value());
  EXPECT_FALSE(check.AddAccepted(T_global_local * at(1.0), at(1.0)).has_value());
  const auto confirmed = check.AddAccepted(T_global_local * Pose2D(0.05, 0.0, 0.0) * at(2.0), at(2.0));
  ASSERT_TRUE(confirmed.has_value());
  EXPECT_NEAR(confirmed->x(), T_global_local.x(), 0.2);
  // A disagreeing proposal (a wrong place) restarts the count.
  EXPECT_FALSE(check.AddAccepted(Pose2D(20.0, 0.0, 0.0) * at(3.0), at(3.0)).has_value());
  EXPECT_EQ(check.agreeing(), 1u);
  check.AddRejected();
  EXPECT_EQ(check.agreeing(), 0u);
}

}  // namespace
}  // namespace wsdf
