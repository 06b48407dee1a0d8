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

/// A relocaliser over every submap of `map`, at the identity (the submaps are in the world frame).
std::unique_ptr<Relocaliser> MakeRelocaliser(const TestMap& map, const RelocaliserOptions& options) {
  auto relocaliser = std::make_unique<Relocaliser>(map.vocabulary, options);
  for (const auto& submap : map.submaps) relocaliser->AddSubmap(submap, Pose2D());
  return relocaliser;
}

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

TEST(Relocaliser, TwoSubmapsAgreeingOnAPoseBelowTheAcceptScoreCorroborateIt) {
  const int rooms = 3;
  const testing::SyntheticWorld world = testing::DistinctRooms(rooms, kSpacingM);
  TestMap map = BuildMap(world, rooms);
  // A second submap of room 1 from other poses (as consecutive submaps share a place).
  map.submaps.push_back(testing::SubmapFromScans(
      world, rooms, testing::PosesInRoom(Eigen::Vector2d(kSpacingM + 4.5, 3.2), 8, 0.9)));
  RelocaliserOptions options;
  options.whole_submap_candidates = 0;
  options.accept_score = 0.99;  // no single match is enough
  options.top_k = static_cast<int>(map.submaps.size());
  const auto corroborating = MakeRelocaliser(map, options);
  options.corroboration_min_score = 0.0;
  const auto single = MakeRelocaliser(map, options);
  const Pose2D start(kSpacingM + 3.0, 2.5, 0.9);
  const QueryMap query = Query(world, start);
  const RelocalisationResult alone =
      single->Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
  EXPECT_EQ(alone.status, RelocalisationStatus::kNotFound) << "score " << alone.score;
  const RelocalisationResult result =
      corroborating->Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
  ASSERT_EQ(result.status, RelocalisationStatus::kAccepted) << "score " << result.score;
  EXPECT_LT(result.score, options.accept_score);
  const int ids[] = {result.submap_id, result.corroborating_submap_id};
  EXPECT_TRUE((ids[0] == 1 && ids[1] == rooms) || (ids[0] == rooms && ids[1] == 1))
      << ids[0] << " " << ids[1];
  const Pose2D error = LastPose(start).inverse() * result.T_global_sensor;
  EXPECT_LT(error.translation().norm(), 0.1);
  EXPECT_LT(std::abs(error.yaw()), 2.0 * std::numbers::pi / 180.0);
  EXPECT_GT(result.confidence, 0.3);
}

TEST(Relocaliser, CorroboratedPosesInIdenticalPlacesAreAmbiguous) {
  // Two identical rooms, each seen by two submaps: each room's pair agrees, and the two rooms score alike.
  const testing::SyntheticWorld world = testing::IdenticalRooms(2, kSpacingM);
  TestMap map = BuildMap(world, 2);
  for (int r = 0; r < 2; ++r)
    map.submaps.push_back(testing::SubmapFromScans(
        world, 2 + r, testing::PosesInRoom(Eigen::Vector2d(r * kSpacingM + 4.5, 3.2), 8, 0.9)));
  RelocaliserOptions options;
  options.accept_score = 0.99;  // no single match is enough (all four score 0.66-0.70, measured)
  const auto corroborating = MakeRelocaliser(map, options);
  options.corroboration_min_score = 0.0;
  const auto single = MakeRelocaliser(map, options);
  const QueryMap query = Query(world, Pose2D(3.0, 2.5, 0.4));
  // Brute force searches all four submaps (RANSAC's look-alike hypotheses are too rough here).
  const RelocalisationResult result = corroborating->RelocaliseBruteForce(query.points_sensor);
  std::size_t found = 0;
  for (const VerifiedCandidate& c : result.diagnostics.candidates) found += c.found;
  ASSERT_EQ(found, 4u);  // else the test would not test the rule
  EXPECT_EQ(result.status, RelocalisationStatus::kAmbiguous) << "score " << result.score;
  EXPECT_LT(result.confidence, 0.3);
  EXPECT_EQ(single->RelocaliseBruteForce(query.points_sensor).status, RelocalisationStatus::kNotFound);
}

TEST(Relocaliser, AQueryWithTooFewFeaturesIsNotLookedUp) {
  const testing::SyntheticWorld world = testing::DistinctRooms(2, kSpacingM);
  const TestMap map = BuildMap(world, 2);
  RelocaliserOptions options;
  const QueryMap query = Query(world, Pose2D(3.0, 2.5, 0.2));
  const RelocalisationResult found =
      MakeRelocaliser(map, options)->Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
  ASSERT_EQ(found.status, RelocalisationStatus::kAccepted);
  EXPECT_FALSE(found.diagnostics.too_few_features);
  options.min_query_features = static_cast<int>(found.diagnostics.query_features) + 1;
  const RelocalisationResult result =
      MakeRelocaliser(map, options)->Relocalise(query.grid, query.T_local_sensor, query.points_sensor);
  EXPECT_EQ(result.status, RelocalisationStatus::kNotFound);
  EXPECT_TRUE(result.diagnostics.too_few_features);
  EXPECT_EQ(result.diagnostics.query_features, found.diagnostics.query_features);
  EXPECT_TRUE(result.diagnostics.candidates.empty());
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
