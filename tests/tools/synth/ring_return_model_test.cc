#include "tools/synth/ring_return_model.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::synth {
namespace {

RingReturnModel Model() {
  RingReturnModelOptions options;
  options.mount_height_m = 0.5;
  options.ceiling_height_m = 3.0;
  options.lens_offset_m = 0.04;
  return RingReturnModel(options);
}

double Horizontal(const RingReturn& r, double elevation_deg) {
  return r.distance_m * std::cos(elevation_deg * std::numbers::pi / 180.0) + 0.04;
}

TEST(RingReturnModelTest, ScanLaserHitsTheWallAtItsHorizontalRange) {
  const RingReturn r = Model().Return(-1.0, true, 12.0);
  EXPECT_EQ(r.surface, Surface::kWall);
  EXPECT_NEAR(Horizontal(r, -1.0), 12.0, 1e-12);
}

TEST(RingReturnModelTest, ScanLaserWithoutWallHasNoReturn) {
  EXPECT_EQ(Model().Return(1.0, true, std::nullopt).surface, Surface::kNone);
}

TEST(RingReturnModelTest, DownwardLaserHitsTheFloorBeforeAFarWall) {
  const RingReturn r = Model().Return(-15.0, false, 10.0);
  EXPECT_EQ(r.surface, Surface::kFloor);
  EXPECT_NEAR(Horizontal(r, -15.0), 0.5 / std::tan(15.0 * std::numbers::pi / 180.0), 1e-12);
}

TEST(RingReturnModelTest, DownwardLaserHitsANearWall) {
  EXPECT_EQ(Model().Return(-15.0, false, 1.0).surface, Surface::kWall);
}

TEST(RingReturnModelTest, UpwardLaserHitsTheCeilingWithoutWall) {
  const RingReturn r = Model().Return(15.0, false, std::nullopt);
  EXPECT_EQ(r.surface, Surface::kCeiling);
  EXPECT_NEAR(r.distance_m * std::sin(15.0 * std::numbers::pi / 180.0), 2.5, 0.02);
}

TEST(RingReturnModelTest, WallNearerThanTheLensOffsetGivesNoReturn) {
  EXPECT_EQ(Model().Return(-1.0, true, 0.01).surface, Surface::kNone);
}

TEST(RingReturnModelTest, OptionsRejectImpossibleGeometry) {
  RingReturnModelOptions options;
  options.mount_height_m = 0.0;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.ceiling_height_m = 0.3;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.lens_offset_m = -0.1;
  EXPECT_NE(options.Validate(), "");
  EXPECT_EQ(RingReturnModelOptions{}.Validate(), "");
}

}  // namespace
}  // namespace wsdf::synth
