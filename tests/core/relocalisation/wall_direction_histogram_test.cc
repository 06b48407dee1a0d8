#include "core/relocalisation/wall_direction_histogram.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/relocalisation/query_map_builder.h"
#include "tests/core/relocalisation/relocalisation_test_world.h"

namespace wsdf {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Distance of two angles modulo 180°.
double DistanceModPi(double a, double b) {
  const double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

TEST(WallDirectionHistogram, RecoversTheRotationBetweenAQueryMapAndItsSubmap) {
  const testing::SyntheticWorld world = testing::DistinctRooms(1, 40.0);
  const auto submap = testing::SubmapFromScans(world, 0, testing::PosesInRoom({4.0, 3.0}, 8, 0.0));
  const WallDirectionHistogram target =
      WallDirectionHistogram::FromGrid(ProbabilityGrid::FromOccupancyGrid(submap->grid()));
  ASSERT_GT(target.total_weight(), 0.0);
  for (const double yaw_rad : {0.0, 0.5, 1.2, 2.0, -0.9}) {
    // The query map's frame is its first scan's: turned by yaw_rad against the submap's (world) frame.
    const QueryMapBuilder builder{QueryMapOptions{}};
    const QueryMap query = builder.Build(testing::QueryScans(world, Pose2D(3.0, 2.5, yaw_rad), 12));
    const WallDirectionHistogram source = WallDirectionHistogram::FromGrid(query.grid);
    const std::vector<double> rotations = source.RotationsOnto(target, 2);
    ASSERT_FALSE(rotations.empty());
    double nearest = std::numbers::pi;
    for (const double rotation : rotations) {
      EXPECT_GE(rotation, 0.0);
      EXPECT_LT(rotation, std::numbers::pi);
      nearest = std::min(nearest, DistanceModPi(rotation, yaw_rad));
    }
    EXPECT_LT(nearest, 3.0 * kDeg) << "yaw " << yaw_rad / kDeg << "°: " << rotations[0] / kDeg << " "
                                   << (rotations.size() > 1 ? rotations[1] / kDeg : -1.0);
  }
}

TEST(WallDirectionHistogram, AMapWithoutWallsProposesNoRotation) {
  const ProbabilityGrid empty = ProbabilityGrid::FromOccupancyGrid(OccupancyGrid(OccupancyGridOptions{}));
  const WallDirectionHistogram none = WallDirectionHistogram::FromGrid(empty);
  EXPECT_EQ(none.total_weight(), 0.0);
  const testing::SyntheticWorld world = testing::DistinctRooms(1, 40.0);
  const auto submap = testing::SubmapFromScans(world, 0, testing::PosesInRoom({4.0, 3.0}, 8, 0.0));
  const WallDirectionHistogram room =
      WallDirectionHistogram::FromGrid(ProbabilityGrid::FromOccupancyGrid(submap->grid()));
  EXPECT_TRUE(none.RotationsOnto(room, 2).empty());
  EXPECT_TRUE(room.RotationsOnto(none, 2).empty());
}

}  // namespace
}  // namespace wsdf
