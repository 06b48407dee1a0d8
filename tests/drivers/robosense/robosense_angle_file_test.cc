#include "drivers/robosense/robosense_angle_file.h"

#include <gtest/gtest.h>

#include <string>

#include "robosense_test_util.h"

namespace wsdf::robosense {
namespace {

std::string SixteenLines(const std::string& first_line) {
  std::string text = first_line + "\n";
  for (int i = 1; i < 16; ++i) text += std::to_string(i) + ".5\n";
  return text;
}

TEST(RoboSenseAngleFileTest, ParsesVerticalAndOptionalHorizontal) {
  const AngleFileResult result = ParseAngleFile(SixteenLines("-14.9994, -4.056\r"));
  ASSERT_TRUE(result.calibration.has_value()) << result.error;
  EXPECT_DOUBLE_EQ(result.calibration->vertical_deg[0], -14.9994);
  EXPECT_EQ(result.calibration->horizontal_cdeg[0], -406);  // Rounded to the nearest 0.01 deg.
  EXPECT_DOUBLE_EQ(result.calibration->vertical_deg[15], 15.5);
  EXPECT_EQ(result.calibration->horizontal_cdeg[15], 0);
}

TEST(RoboSenseAngleFileTest, IgnoresBlankLinesAndTabs) {
  const AngleFileResult result = ParseAngleFile("\n\t1.0,\t2.0\t\n\n" + SixteenLines("3").substr(2));
  ASSERT_TRUE(result.calibration.has_value()) << result.error;
  EXPECT_EQ(result.calibration->horizontal_cdeg[0], 200);
}

TEST(RoboSenseAngleFileTest, RejectsWrongLineCount) {
  EXPECT_FALSE(ParseAngleFile("1.0\n2.0\n").calibration.has_value());
  EXPECT_FALSE(ParseAngleFile(SixteenLines("1.0") + "17.0\n").calibration.has_value());
  EXPECT_FALSE(ParseAngleFile("").calibration.has_value());
}

TEST(RoboSenseAngleFileTest, RejectsGarbageAndImpossibleAngles) {
  EXPECT_NE(ParseAngleFile(SixteenLines("abc")).error, "");
  EXPECT_NE(ParseAngleFile(SixteenLines("1.0,x")).error, "");
  EXPECT_NE(ParseAngleFile(SixteenLines("1.0 2.0")).error, "");
  EXPECT_NE(ParseAngleFile(SixteenLines("95.0")).error, "");
  EXPECT_NE(ParseAngleFile(SixteenLines("1.0,120")).error, "");
  EXPECT_NE(ParseAngleFile(SixteenLines("nan")).error, "");
}

TEST(RoboSenseAngleFileTest, LoadsTheReferenceAngleFixture) {
  const AngleFileResult result = LoadAngleFile(test_util::DataPath("helios16p-reference-angles.csv"));
  ASSERT_TRUE(result.calibration.has_value()) << result.error;
  EXPECT_DOUBLE_EQ(result.calibration->vertical_deg[3], 8.89);
  EXPECT_EQ(result.calibration->horizontal_cdeg[1], 361);
}

TEST(RoboSenseAngleFileTest, MissingFileIsAnError) {
  const AngleFileResult result = LoadAngleFile("/nonexistent/angles.csv");
  EXPECT_FALSE(result.calibration.has_value());
  EXPECT_NE(result.error.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace wsdf::robosense
