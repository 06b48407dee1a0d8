#include "core/scan_projection/scan_projector.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/core/scan_projection/deskew_test_world.h"

namespace wsdf {
namespace {

const SensorTime kStamp = SensorTimeFromSeconds(2000.0);

ScanProjectionOptions RingOptions() {
  ScanProjectionOptions options;
  options.mode = ProjectionMode::kRingSelection;
  options.rings = {7, 8};
  options.beams = 360;  // 1° bins: bin i centred on -180° + i°.
  return options;
}

std::size_t BinOf(double angle_deg) { return static_cast<std::size_t>(std::lround(angle_deg + 180.0)) % 360; }

TimedPoint3d At(double range_m, double angle_deg, float z_m, std::uint16_t ring, float t_s = 0.0f) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  return {static_cast<float>(range_m * std::cos(a)), static_cast<float>(range_m * std::sin(a)), z_m, ring,
          t_s};
}

TEST(ScanProjectorTest, OutputCoversTheFullTurnWithEmptyBinsAtRangeMax) {
  const ScanProjector projector(RingOptions());
  const LaserScan scan = projector.Project({}, kStamp, nullptr, nullptr);
  ASSERT_EQ(scan.ranges_m.size(), 360u);
  EXPECT_DOUBLE_EQ(scan.angle_min_rad, -std::numbers::pi);
  EXPECT_NEAR(scan.angle_increment_rad, std::numbers::pi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(scan.range_max_m, 100.0);
  for (const float r : scan.ranges_m) EXPECT_FLOAT_EQ(r, 100.0f);
}

TEST(ScanProjectorTest, RingSelectionKeepsOnlyTheListedRings) {
  const ScanProjector projector(RingOptions());
  const std::vector<TimedPoint3d> points = {At(5.0, 30.0, 0.0f, 7), At(6.0, 60.0, 0.0f, 8),
                                            At(7.0, 90.0, 0.0f, 3), At(8.0, 120.0, 0.0f, 200)};
  ScanProjectionStats stats;
  const LaserScan scan = projector.Project(points, kStamp, nullptr, &stats);
  EXPECT_NEAR(scan.ranges_m[BinOf(30.0)], 5.0f, 1e-5);
  EXPECT_NEAR(scan.ranges_m[BinOf(60.0)], 6.0f, 1e-5);
  EXPECT_FLOAT_EQ(scan.ranges_m[BinOf(90.0)], 100.0f);
  EXPECT_FLOAT_EQ(scan.ranges_m[BinOf(120.0)], 100.0f);
  EXPECT_EQ(stats.dropped_by_ring, 2u);
  EXPECT_EQ(stats.binned, 2u);
  EXPECT_EQ(stats.bins_filled, 2u);
}

TEST(ScanProjectorTest, HeightBandUsesBaseFrameHeightsAfterTheMount) {
  ScanProjectionOptions options = RingOptions();
  options.mode = ProjectionMode::kHeightBand;
  options.z_min_m = 0.2;
  options.z_max_m = 2.0;
  options.mount.z_m = 0.5;
  const ScanProjector projector(options);
  const std::vector<TimedPoint3d> points = {At(5.0, 10.0, -0.4f, 0),   // base z 0.1: below
                                            At(5.0, 20.0, -0.2f, 0),   // base z 0.3: in
                                            At(5.0, 30.0, 1.4f, 15),   // base z 1.9: in
                                            At(5.0, 40.0, 1.6f, 15)};  // base z 2.1: above
  ScanProjectionStats stats;
  const LaserScan scan = projector.Project(points, kStamp, nullptr, &stats);
  EXPECT_EQ(stats.dropped_by_band, 2u);
  EXPECT_EQ(stats.binned, 2u);
  EXPECT_FLOAT_EQ(scan.ranges_m[BinOf(10.0)], 100.0f);
  EXPECT_NEAR(scan.ranges_m[BinOf(20.0)], 5.0f, 1e-5);
  EXPECT_NEAR(scan.ranges_m[BinOf(30.0)], 5.0f, 1e-5);
}

TEST(ScanProjectorTest, NearestPointPerBinWins) {
  const ScanProjector projector(RingOptions());
  const std::vector<TimedPoint3d> points = {At(9.0, 45.2, 0.0f, 7), At(4.0, 44.8, 0.0f, 8),
                                            At(6.0, 45.0, 0.0f, 7)};
  const LaserScan scan = projector.Project(points, kStamp, nullptr, nullptr);
  EXPECT_NEAR(scan.ranges_m[BinOf(45.0)], 4.0f, 1e-5);
}

TEST(ScanProjectorTest, MountYawAndOffsetMoveTheScanIntoTheBaseFrame) {
  ScanProjectionOptions options = RingOptions();
  options.mount.x_m = 1.0;
  options.mount.yaw_rad = std::numbers::pi / 2;  // Sensor looks to the left.
  const ScanProjector projector(options);
  const std::vector<TimedPoint3d> points = {At(3.0, 0.0, 0.0f, 7)};  // Base (1, 3).
  const LaserScan scan = projector.Project(points, kStamp, nullptr, nullptr);
  const double angle_deg = std::atan2(3.0, 1.0) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(scan.ranges_m[BinOf(angle_deg)], std::hypot(1.0, 3.0), 1e-5);
}

TEST(ScanProjectorTest, NonFiniteAndOutOfRangePointsAreCountedAndDropped) {
  const ScanProjector projector(RingOptions());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<TimedPoint3d> points = {
      {nan, 0.0f, 0.0f, 7, 0.0f}, {1.0f, std::numeric_limits<float>::infinity(), 0.0f, 7, 0.0f},
      At(0.2, 0.0, 0.0f, 7),      At(150.0, 0.0, 0.0f, 7),
      At(100.0, 10.0, 0.0f, 7),   At(99.0, 20.0, 0.0f, 7)};
  ScanProjectionStats stats;
  const LaserScan scan = projector.Project(points, kStamp, nullptr, &stats);
  EXPECT_EQ(stats.points_in, 6u);
  EXPECT_EQ(stats.non_finite, 2u);
  EXPECT_EQ(stats.dropped_by_range, 3u);
  EXPECT_EQ(stats.binned, 1u);
  EXPECT_NEAR(scan.ranges_m[BinOf(20.0)], 99.0f, 1e-4);
  EXPECT_EQ(stats.non_finite + stats.dropped_by_ring + stats.dropped_by_band + stats.dropped_by_range +
                stats.dropped_without_pose + stats.binned,
            stats.points_in);
}

TEST(ScanProjectorTest, StampIsTheLastPointsTime) {
  const ScanProjector projector(RingOptions());
  const std::vector<TimedPoint3d> points = {At(5.0, 0.0, 0.0f, 3, 0.025f), At(5.0, 0.0, 0.0f, 7, 0.05f),
                                            At(5.0, 0.0, 0.0f, 7, 0.01f)};
  const LaserScan scan = projector.Project(points, kStamp, nullptr, nullptr);
  // Offsets are single precision: equal to well below a microsecond.
  EXPECT_NEAR(ToSeconds(scan.stamp - kStamp), 0.05, 1e-7);
}

// The straight wall x = 5 m, seen during a 3 rad/s turn, in the projected scan: the range in the bin at
// angle a must be 5 / cos(a) when de-skewed.
double WorstWallError(const LaserScan& scan) {
  double worst = 0.0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (double{scan.ranges_m[i]} >= scan.range_max_m) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    worst = std::max(worst, std::abs(double{scan.ranges_m[i]} * std::cos(a) - 5.0));
  }
  return worst;
}

TEST(ScanProjectorTest, DeskewStraightensAWallSeenDuringAFastTurn) {
  ScanProjectionOptions options = RingOptions();
  options.beams = 3600;
  const ScanProjector projector(options);
  const SensorTime reference = kStamp + std::chrono::milliseconds(100);
  const MotionModel motion = test::TurningRobot(reference, 3.0);
  const std::vector<TimedPoint3d> points = test::WallSeenWhileTurning(motion, kStamp, 0.1, 2000, 5.0);
  ScanProjectionStats stats;
  const LaserScan skewed = projector.Project(points, kStamp, nullptr, nullptr);
  const LaserScan deskewed = projector.Project(points, kStamp, &motion, &stats);
  EXPECT_NEAR(ToSeconds(deskewed.stamp - reference), 0.0, 1e-7);
  EXPECT_EQ(stats.deskewed, 2000u);
  // A 0.1° bin holds points up to 0.05° off its centre: ≤ 5 mm of range error on this wall.
  EXPECT_LT(WorstWallError(deskewed), 0.01);
  EXPECT_GT(WorstWallError(skewed), 0.3);
}

TEST(ScanProjectorTest, EmptyMotionFunctionMeansNoDeskew) {
  const ScanProjector projector(RingOptions());
  const MotionModel empty;
  ScanProjectionStats stats;
  projector.Project(std::vector<TimedPoint3d>{At(5.0, 0.0, 0.0f, 7)}, kStamp, &empty, &stats);
  EXPECT_EQ(stats.deskewed, 0u);
  EXPECT_EQ(stats.binned, 1u);
}

TEST(ScanProjectorTest, ConvertsDriverStylePoints) {
  struct DriverPoint {
    float x_m, y_m, z_m, intensity;
    std::uint16_t ring;
    float time_offset_s;
  };
  const std::vector<DriverPoint> in = {{1.0f, 2.0f, 3.0f, 50.0f, 7, 0.01f}};
  std::vector<TimedPoint3d> out;
  ToTimedPoints(std::span<const DriverPoint>(in), &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FLOAT_EQ(out[0].z_m, 3.0f);
  EXPECT_EQ(out[0].ring, 7);
  EXPECT_FLOAT_EQ(out[0].time_offset_s, 0.01f);
}

}  // namespace
}  // namespace wsdf
