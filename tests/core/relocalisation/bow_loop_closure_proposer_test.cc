#include "core/relocalisation/bow_loop_closure_proposer.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/front_end/scan_filter.h"
#include "tests/core/relocalisation/relocalisation_test_world.h"

namespace wsdf {
namespace {

constexpr double kSpacingM = 40.0;
constexpr double kDeg = std::numbers::pi / 180.0;

// A second visit to room `room`: a finished submap of scans from other poses than the map's (the world
// frame is its grid frame), and the last scan's pose and points.
struct Revisit {
  std::shared_ptr<const Submap> submap;
  Pose2D T_grid_sensor;
  std::vector<Eigen::Vector2d> points_sensor;
};

Revisit MakeRevisit(const testing::SyntheticWorld& world, int room, int id) {
  Revisit revisit;
  const std::vector<Pose2D> poses =
      testing::PosesInRoom(Eigen::Vector2d(room * kSpacingM + 3.5, 2.8), 8, 0.9 + 0.2 * room);
  revisit.submap = testing::SubmapFromScans(world, id, poses);
  revisit.T_grid_sensor = poses.back();
  revisit.points_sensor = FilterScan(world.Scan(poses.back()), ScanFilterOptions{}).points_sensor;
  return revisit;
}

void ExpectPose(const Pose2D& expected, const Pose2D& actual) {
  const Pose2D error = expected.inverse() * actual;
  EXPECT_LT(error.translation().norm(), 0.1);
  EXPECT_LT(std::abs(error.yaw()), 2.0 * kDeg);
}

TEST(BowLoopClosureProposer, ProposesTheRevisitedSubmapAtTheSensorsGlobalPose) {
  const int rooms = 4;
  const testing::SyntheticWorld world = testing::DistinctRooms(rooms, kSpacingM);
  const testing::RoomSubmaps map = testing::BuildRoomSubmaps(world, rooms, kSpacingM);
  BowLoopClosureProposer proposer(map.vocabulary, BowLoopClosureProposer::DefaultOptions());
  // The map's grid frames sit at T_global_grid in the global frame: the proposal must be global too.
  const Pose2D T_global_grid(5.0, -2.0, 0.3);
  for (const auto& submap : map.submaps) proposer.AddSubmap(submap, T_global_grid);
  for (int room = 0; room < rooms; ++room) {
    const Revisit revisit = MakeRevisit(world, room, rooms + room);
    const auto proposal = proposer.Propose(revisit.submap, revisit.T_grid_sensor, revisit.points_sensor);
    ASSERT_TRUE(proposal.has_value()) << "room " << room;
    EXPECT_EQ(proposal->submap_id, room);
    ExpectPose(T_global_grid * revisit.T_grid_sensor, proposal->T_global_sensor);
  }
  EXPECT_EQ(proposer.queries(), static_cast<std::size_t>(rooms));
  EXPECT_EQ(proposer.accepted(), static_cast<std::size_t>(rooms));
}

TEST(BowLoopClosureProposer, FollowsTheSubmapsOptimisedPoses) {
  const testing::SyntheticWorld world = testing::DistinctRooms(3, kSpacingM);
  const testing::RoomSubmaps map = testing::BuildRoomSubmaps(world, 3, kSpacingM);
  BowLoopClosureProposer proposer(map.vocabulary, BowLoopClosureProposer::DefaultOptions());
  for (const auto& submap : map.submaps) proposer.AddSubmap(submap, Pose2D());
  const Pose2D moved(-3.0, 1.0, -0.5);
  proposer.SetSubmapPose(1, moved);
  const Revisit revisit = MakeRevisit(world, 1, 3);
  const auto proposal = proposer.Propose(revisit.submap, revisit.T_grid_sensor, revisit.points_sensor);
  ASSERT_TRUE(proposal.has_value());
  EXPECT_EQ(proposal->submap_id, 1);
  ExpectPose(moved * revisit.T_grid_sensor, proposal->T_global_sensor);
}

TEST(BowLoopClosureProposer, ProposesNothingForAPlaceNotInTheDatabaseAndThenFindsItOnceAdded) {
  const testing::SyntheticWorld world = testing::DistinctRooms(4, kSpacingM);
  const testing::RoomSubmaps map = testing::BuildRoomSubmaps(world, 4, kSpacingM);
  BowLoopClosureProposer proposer(map.vocabulary, BowLoopClosureProposer::DefaultOptions());
  EXPECT_FALSE(proposer.Propose(map.submaps[0], Pose2D(4.0, 3.0, 0.0), {}).has_value());  // empty database
  for (int r = 0; r < 3; ++r) proposer.AddSubmap(map.submaps[static_cast<std::size_t>(r)], Pose2D());
  // Room 3 was looked up before it is added (as the back-end does with every finished submap) ...
  const Revisit first = MakeRevisit(world, 3, 4);
  EXPECT_FALSE(proposer.Propose(map.submaps[3], first.T_grid_sensor, first.points_sensor).has_value());
  proposer.AddSubmap(map.submaps[3], Pose2D());
  // ... and once added (with the description made for that query), a revisit finds it.
  const auto proposal = proposer.Propose(first.submap, first.T_grid_sensor, first.points_sensor);
  ASSERT_TRUE(proposal.has_value());
  EXPECT_EQ(proposal->submap_id, 3);
  ExpectPose(first.T_grid_sensor, proposal->T_global_sensor);
  EXPECT_EQ(proposer.queries(), 3u);
  EXPECT_EQ(proposer.accepted(), 1u);
}

}  // namespace
}  // namespace wsdf
