#include "core/scan_projection/deskew_points.h"

#include <limits>

#include <gtest/gtest.h>

#include "tests/core/scan_projection/deskew_test_world.h"

namespace wsdf {
namespace {

constexpr double kSweepS = 0.1;
constexpr double kWallXM = 5.0;
const SensorTime kFrameStamp = SensorTimeFromSeconds(1000.0);
const SensorTime kReference = kFrameStamp + SensorDuration(std::llround(kSweepS * 1e9));

TEST(DeskewPointsTest, StraightWallSeenDuringFastTurnIsBentBeforeAndStraightAfter) {
  const MotionModel motion = test::TurningRobot(kReference, 3.0);  // 3 rad/s: 17° during the sweep.
  std::vector<TimedPoint3d> points = test::WallSeenWhileTurning(motion, kFrameStamp, kSweepS, 200, kWallXM);
  EXPECT_GT(test::MaxWallDeviation(points, kWallXM), 0.3);
  const DeskewStats stats = DeskewPoints(&points, kFrameStamp, kReference, motion, DeskewOptions{});
  EXPECT_LT(test::MaxWallDeviation(points, kWallXM), 1e-4);
  EXPECT_EQ(stats.points_in, 200u);
  EXPECT_EQ(stats.deskewed, 200u);
  EXPECT_EQ(stats.without_pose_kept, 0u);
  EXPECT_FALSE(stats.reference_pose_missing);
}

TEST(DeskewPointsTest, QueryingEveryPointGivesTheSameResultAsSampledMotion) {
  const MotionModel motion = test::TurningRobot(kReference, 3.0);
  std::vector<TimedPoint3d> exact = test::WallSeenWhileTurning(motion, kFrameStamp, kSweepS, 200, kWallXM);
  std::vector<TimedPoint3d> sampled = exact;
  DeskewOptions every_point;
  every_point.pose_sample_interval_s = 0.0;
  DeskewPoints(&exact, kFrameStamp, kReference, motion, every_point);
  DeskewPoints(&sampled, kFrameStamp, kReference, motion, DeskewOptions{});
  for (std::size_t i = 0; i < exact.size(); ++i) {
    EXPECT_NEAR(exact[i].x_m, sampled[i].x_m, 1e-4);
    EXPECT_NEAR(exact[i].y_m, sampled[i].y_m, 1e-4);
  }
  EXPECT_LT(test::MaxWallDeviation(exact, kWallXM), 1e-4);
}

TEST(DeskewPointsTest, TranslationIsCompensatedAndHeightKept) {
  // Driving forward at 2 m/s towards the wall: earlier points were measured farther away.
  const MotionModel motion = [](SensorTime t) -> std::optional<Pose2D> {
    return Pose2D(2.0 * ToSeconds(t - kReference), 0.0, 0.0);
  };
  std::vector<TimedPoint3d> points = {{7.0f, 0.0f, 0.5f, 3, 0.0f}, {5.0f, 0.0f, 0.7f, 3, 0.1f}};
  DeskewPoints(&points, kFrameStamp, kReference, motion, DeskewOptions{});
  EXPECT_NEAR(points[0].x_m, 6.8, 1e-5);  // 7 m, 0.1 s earlier at 2 m/s: 0.2 m behind the reference.
  EXPECT_NEAR(points[1].x_m, 5.0, 1e-5);
  EXPECT_FLOAT_EQ(points[0].z_m, 0.5f);
  EXPECT_FLOAT_EQ(points[1].z_m, 0.7f);
}

// A motion model that only knows the second half of the sweep.
MotionModel KnownFromHalfway() {
  return [](SensorTime t) -> std::optional<Pose2D> {
    if (t < kFrameStamp + std::chrono::milliseconds(50)) return std::nullopt;
    return Pose2D(0.0, 0.0, 3.0 * ToSeconds(t - kReference));
  };
}

TEST(DeskewPointsTest, PointsWithoutPoseAreKeptUnchangedAndCounted) {
  std::vector<TimedPoint3d> points = {{1.0f, 2.0f, 0.0f, 0, 0.01f}, {1.0f, 2.0f, 0.0f, 0, 0.09f}};
  DeskewOptions every_point;
  every_point.pose_sample_interval_s = 0.0;
  const DeskewStats stats = DeskewPoints(&points, kFrameStamp, kReference, KnownFromHalfway(), every_point);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_FLOAT_EQ(points[0].x_m, 1.0f);
  EXPECT_FLOAT_EQ(points[0].y_m, 2.0f);
  EXPECT_NE(points[1].x_m, 1.0f);
  EXPECT_EQ(stats.without_pose_kept, 1u);
  EXPECT_EQ(stats.deskewed, 1u);
}

TEST(DeskewPointsTest, PointsWithoutPoseAreDroppedWhenAsked) {
  std::vector<TimedPoint3d> points = {{1.0f, 2.0f, 0.0f, 0, 0.01f}, {3.0f, 4.0f, 0.0f, 0, 0.09f}};
  DeskewOptions drop;
  drop.drop_points_without_pose = true;
  const DeskewStats stats = DeskewPoints(&points, kFrameStamp, kReference, KnownFromHalfway(), drop);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].time_offset_s, 0.09f, 1e-6);
  EXPECT_EQ(stats.without_pose_dropped, 1u);
}

TEST(DeskewPointsTest, MissingReferencePoseLeavesEveryPointAsMeasured) {
  const MotionModel never = [](SensorTime) -> std::optional<Pose2D> { return std::nullopt; };
  std::vector<TimedPoint3d> points = {{1.0f, 2.0f, 0.0f, 0, 0.01f}, {3.0f, 4.0f, 0.0f, 0, 0.09f}};
  const DeskewStats stats = DeskewPoints(&points, kFrameStamp, kReference, never, DeskewOptions{});
  EXPECT_TRUE(stats.reference_pose_missing);
  EXPECT_EQ(stats.without_pose_kept, 2u);
  EXPECT_FLOAT_EQ(points[1].x_m, 3.0f);
}

TEST(DeskewPointsTest, NonFiniteOrNegativeTimesAreCountedAndNotMoved) {
  const MotionModel motion = test::TurningRobot(kReference, 3.0);
  std::vector<TimedPoint3d> points = {{1.0f, 0.0f, 0.0f, 0, std::numeric_limits<float>::quiet_NaN()},
                                      {1.0f, 0.0f, 0.0f, 0, -0.5f},
                                      {1.0f, 0.0f, 0.0f, 0, 0.05f}};
  const DeskewStats stats = DeskewPoints(&points, kFrameStamp, kReference, motion, DeskewOptions{});
  EXPECT_EQ(stats.non_finite_time, 2u);
  EXPECT_EQ(stats.without_pose_kept, 2u);
  EXPECT_EQ(stats.deskewed, 1u);
  EXPECT_FLOAT_EQ(points[0].y_m, 0.0f);
  EXPECT_FLOAT_EQ(points[1].y_m, 0.0f);
}

TEST(DeskewPointsTest, EmptyInputIsFine) {
  std::vector<TimedPoint3d> points;
  const DeskewStats stats =
      DeskewPoints(&points, kFrameStamp, kReference, test::TurningRobot(kReference, 1.0), DeskewOptions{});
  EXPECT_EQ(stats.points_in, 0u);
  EXPECT_TRUE(points.empty());
}

}  // namespace
}  // namespace wsdf
