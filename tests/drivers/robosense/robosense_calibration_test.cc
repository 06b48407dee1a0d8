#include "drivers/robosense/robosense_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wsdf::robosense {
namespace {

TEST(RoboSenseCalibrationTest, Rs16RingsFollowTheNonMonotonicLaserOrder) {
  const auto rings = RoboSenseCalibration::Defaults(RoboSenseModel::kRs16).Rings();
  const std::array<std::uint16_t, 16> expected = {0, 1, 2, 3, 4, 5, 6, 7, 15, 14, 13, 12, 11, 10, 9, 8};
  EXPECT_EQ(rings, expected);
}

TEST(RoboSenseCalibrationTest, HeliosRingsRankByElevation) {
  const auto rings = RoboSenseCalibration::Defaults(RoboSenseModel::kHelios16P).Rings();
  EXPECT_EQ(rings[0], 15);  // +14.94 deg, the highest.
  EXPECT_EQ(rings[15], 0);  // -8.01 deg, the lowest.
  EXPECT_EQ(rings[9], 6);   // 0 deg.
}

TEST(RoboSenseCalibrationTest, ValidateRejectsImpossibleAngles) {
  RoboSenseCalibration calibration = RoboSenseCalibration::Defaults(RoboSenseModel::kRs16);
  EXPECT_EQ(calibration.Validate(), "");
  calibration.vertical_deg[4] = std::nan("");
  EXPECT_NE(calibration.Validate(), "");
  calibration.vertical_deg[4] = 0.0;
  calibration.horizontal_cdeg[2] = 9000;
  EXPECT_NE(calibration.Validate(), "");
}

TEST(RoboSenseModelTest, ParsesModelNames) {
  EXPECT_EQ(ParseModelName("rs16"), RoboSenseModel::kRs16);
  EXPECT_EQ(ParseModelName("helios16p"), RoboSenseModel::kHelios16P);
  EXPECT_FALSE(ParseModelName("RS16").has_value());
  EXPECT_EQ(ModelName(RoboSenseModel::kHelios16P), "helios16p");
  EXPECT_DOUBLE_EQ(ModelConstants(RoboSenseModel::kRs16).firing_us[31], 55.5 + 15 * 2.8);
}

}  // namespace
}  // namespace wsdf::robosense
