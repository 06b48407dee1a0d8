#include "drivers/carmen/carmen_log_parser.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace wsdf::carmen {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

CarmenLaserRecord ExpectLaser(const CarmenLine& line) {
  if (const auto* error = std::get_if<CarmenParseError>(&line)) ADD_FAILURE() << error->message;
  EXPECT_TRUE(std::holds_alternative<CarmenLaserRecord>(line));
  return std::holds_alternative<CarmenLaserRecord>(line) ? std::get<CarmenLaserRecord>(line)
                                                         : CarmenLaserRecord{};
}

std::string ExpectError(const CarmenLine& line) {
  EXPECT_TRUE(std::holds_alternative<CarmenParseError>(line));
  return std::holds_alternative<CarmenParseError>(line) ? std::get<CarmenParseError>(line).message : "";
}

// n beams of 1.5 m, poses and stamps as given.
std::string FlaserLine(int beams, const std::string& tail = "1 2 0.5 3 4 0.25 100.5 host 100.75") {
  std::string line = "FLASER " + std::to_string(beams);
  for (int i = 0; i < beams; ++i) line += " 1.5";
  return line + " " + tail;
}

TEST(CarmenLogParserTest, ParsesFlaserFieldsAndPoses) {
  const CarmenLaserRecord record =
      ExpectLaser(ParseCarmenLine("FLASER 3 1.0 2.5 3.25 1 2 0.5 3 4 0.25 100.5 b21 100.75"));
  EXPECT_EQ(record.type, CarmenLaserRecord::Type::kFlaser);
  ASSERT_EQ(record.scan.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(record.scan.ranges_m[0], 1.0f);
  EXPECT_FLOAT_EQ(record.scan.ranges_m[2], 3.25f);
  EXPECT_DOUBLE_EQ(record.laser_pose.x(), 1.0);
  EXPECT_DOUBLE_EQ(record.laser_pose.y(), 2.0);
  EXPECT_DOUBLE_EQ(record.laser_pose.yaw(), 0.5);
  EXPECT_DOUBLE_EQ(record.robot_pose.x(), 3.0);
  EXPECT_DOUBLE_EQ(record.robot_pose.yaw(), 0.25);
  EXPECT_DOUBLE_EQ(record.ipc_timestamp_s, 100.5);
  EXPECT_DOUBLE_EQ(record.logger_timestamp_s, 100.75);
  EXPECT_EQ(record.scan.stamp, SensorTimeFromSeconds(100.5));
  EXPECT_DOUBLE_EQ(record.scan.range_max_m, 81.9);
  EXPECT_DOUBLE_EQ(record.scan.angle_min_rad, -std::numbers::pi / 2.0);
  EXPECT_DOUBLE_EQ(record.scan.angle_increment_rad, std::numbers::pi / 2.0);  // 180 deg / (n - 1).
}

TEST(CarmenLogParserTest, FlaserBeamGeometryFollowsCarmenConvention) {
  EXPECT_NEAR(ExpectLaser(ParseCarmenLine(FlaserLine(361))).scan.angle_increment_rad, 0.5 * kDeg, 1e-15);
  EXPECT_NEAR(ExpectLaser(ParseCarmenLine(FlaserLine(360))).scan.angle_increment_rad, 0.5 * kDeg, 1e-15);
  EXPECT_NEAR(ExpectLaser(ParseCarmenLine(FlaserLine(181))).scan.angle_increment_rad, 1.0 * kDeg, 1e-15);
  // 180 beams: first at -90 deg, 1 deg apart, so the last is at +89 deg.
  const CarmenLaserRecord record = ExpectLaser(ParseCarmenLine(FlaserLine(180)));
  EXPECT_NEAR(record.scan.angle_increment_rad, 1.0 * kDeg, 1e-15);
  EXPECT_NEAR(record.scan.angle_min_rad + 179 * record.scan.angle_increment_rad, 89.0 * kDeg, 1e-12);
}

TEST(CarmenLogParserTest, FlaserMaxRangeComesFromOptions) {
  CarmenParserOptions options;
  options.flaser_max_range_m = 50.0;
  EXPECT_DOUBLE_EQ(ExpectLaser(ParseCarmenLine(FlaserLine(2), options)).scan.range_max_m, 50.0);
}

TEST(CarmenLogParserTest, KeepsNonFiniteAndNegativeRanges) {
  const CarmenLaserRecord record = ExpectLaser(ParseCarmenLine("FLASER 4 nan inf -1 +2 0 0 0 0 0 0 1 h 1"));
  ASSERT_EQ(record.scan.ranges_m.size(), 4u);
  EXPECT_TRUE(std::isnan(record.scan.ranges_m[0]));
  EXPECT_TRUE(std::isinf(record.scan.ranges_m[1]));
  EXPECT_FLOAT_EQ(record.scan.ranges_m[2], -1.0f);
  EXPECT_FLOAT_EQ(record.scan.ranges_m[3], 2.0f);
}

TEST(CarmenLogParserTest, AcceptsTabsAndCarriageReturn) {
  EXPECT_EQ(ExpectLaser(ParseCarmenLine("FLASER\t2 1 2\t0 0 0 0 0 0 5 h 5\r")).scan.ranges_m.size(), 2u);
}

TEST(CarmenLogParserTest, ParsesOdom) {
  const CarmenLine line = ParseCarmenLine("ODOM 1 2 0.5 0.1 -0.2 0.3 10.25 pippo 10.5");
  ASSERT_TRUE(std::holds_alternative<CarmenOdomRecord>(line));
  const CarmenOdomRecord& odom = std::get<CarmenOdomRecord>(line);
  EXPECT_DOUBLE_EQ(odom.pose.x(), 1.0);
  EXPECT_DOUBLE_EQ(odom.pose.y(), 2.0);
  EXPECT_DOUBLE_EQ(odom.pose.yaw(), 0.5);
  EXPECT_DOUBLE_EQ(odom.tv_m_per_s, 0.1);
  EXPECT_DOUBLE_EQ(odom.rv_rad_per_s, -0.2);
  EXPECT_DOUBLE_EQ(odom.accel_m_per_s2, 0.3);
  EXPECT_DOUBLE_EQ(odom.ipc_timestamp_s, 10.25);
  EXPECT_DOUBLE_EQ(odom.logger_timestamp_s, 10.5);
}

TEST(CarmenLogParserTest, ParsesRobotLaser1WithItsOwnGeometry) {
  const CarmenLaserRecord record =
      ExpectLaser(ParseCarmenLine("ROBOTLASER1 0 -1.5 3.0 0.02 40.5 0.01 0 3 1 2 3 2 10 20 0.1 0.2 0.3 0.4 "
                                  "0.5 0.6 0.7 0 0 0 0 55.5 h 55.75"));
  EXPECT_EQ(record.type, CarmenLaserRecord::Type::kRobotLaser1);
  EXPECT_DOUBLE_EQ(record.scan.angle_min_rad, -1.5);
  EXPECT_DOUBLE_EQ(record.scan.angle_increment_rad, 0.02);
  EXPECT_DOUBLE_EQ(record.scan.range_max_m, 40.5);
  ASSERT_EQ(record.scan.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(record.scan.ranges_m[1], 2.0f);
  EXPECT_DOUBLE_EQ(record.laser_pose.x(), 0.1);
  EXPECT_DOUBLE_EQ(record.laser_pose.yaw(), 0.3);
  EXPECT_DOUBLE_EQ(record.robot_pose.x(), 0.4);
  EXPECT_DOUBLE_EQ(record.robot_pose.yaw(), 0.6);
  EXPECT_DOUBLE_EQ(record.ipc_timestamp_s, 55.5);
  EXPECT_DOUBLE_EQ(record.logger_timestamp_s, 55.75);
}

TEST(CarmenLogParserTest, SkipsBlankCommentAndOtherMessages) {
  using Reason = CarmenSkippedLine::Reason;
  const auto reason = [](std::string_view text) {
    const CarmenLine line = ParseCarmenLine(text);
    EXPECT_TRUE(std::holds_alternative<CarmenSkippedLine>(line)) << text;
    return std::holds_alternative<CarmenSkippedLine>(line) ? std::get<CarmenSkippedLine>(line).reason
                                                           : Reason::kBlank;
  };
  EXPECT_EQ(reason(""), Reason::kBlank);
  EXPECT_EQ(reason("  \t\r"), Reason::kBlank);
  EXPECT_EQ(reason("# message formats defined: PARAM SYNC ODOM"), Reason::kComment);
  EXPECT_EQ(reason("#FLASER 1 2"), Reason::kComment);
  EXPECT_EQ(reason("PARAM robot_frontlaser_offset 0.0 nohost 0"), Reason::kOtherMessage);
  EXPECT_EQ(reason("NEFF 15"), Reason::kOtherMessage);
  EXPECT_EQ(reason("RAWLASER1 garbage"), Reason::kOtherMessage);
}

TEST(CarmenLogParserTest, RejectsWrongFlaserTokenCount) {
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 3 1 2 0 0 0 0 0 0 1 h 1")),
            "FLASER: expected 14 tokens, got 13");
  EXPECT_EQ(ExpectError(ParseCarmenLine(FlaserLine(2) + " extra")), "FLASER: expected 13 tokens, got 14");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER")), "FLASER: expected at least 12 tokens, got 1");
}

TEST(CarmenLogParserTest, RejectsBadBeamCount) {
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER abc 1 2")), "FLASER: beam count \"abc\" is not an integer");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 2.5 1 2")), "FLASER: beam count \"2.5\" is not an integer");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER -1 1 2")), "FLASER: beam count -1 is negative");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 0 0 0 0 0 0 0 1 h 1")), "FLASER: beam count is 0");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 10001 1")),
            "FLASER: beam count 10001 exceeds the limit of 10000");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 99999999999999999999 1")),
            "FLASER: beam count \"99999999999999999999\" is not an integer");
}

TEST(CarmenLogParserTest, RejectsNonNumericTokens) {
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 3 1 x 3 0 0 0 0 0 0 1 h 1")),
            "FLASER: range 2 \"x\" is not a number");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 2 1 1.5m 0 0 0 0 0 0 1 h 1")),
            "FLASER: range 2 \"1.5m\" is not a number");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 2 1 2 0 0 zero 0 0 0 1 h 1")),
            "FLASER: theta \"zero\" is not a number");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 2 1 2 0 0 0 0 0 0 1 h later")),
            "FLASER: logger_timestamp \"later\" is not a number");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ODOM 1 2 q 0 0 0 1 h 1")), "ODOM: theta \"q\" is not a number");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ODOM 1 2 0 fast 0 0 1 h 1")), "ODOM: tv \"fast\" is not a number");
}

TEST(CarmenLogParserTest, RejectsNonFinitePosesAndTimestamps) {
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 2 1 2 nan 0 0 0 0 0 1 h 1")), "FLASER: x is not finite");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 2 1 2 0 0 0 0 0 -inf 1 h 1")),
            "FLASER: odom_theta is not finite");
  EXPECT_EQ(ExpectError(ParseCarmenLine("FLASER 2 1 2 0 0 0 0 0 0 inf h 1")),
            "FLASER: ipc_timestamp is not finite");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ODOM 1 nan 0 0 0 0 1 h 1")), "ODOM: y is not finite");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ODOM 1 2 0 0 0 0 1e999 h 1")),
            "ODOM: ipc_timestamp \"1e999\" is not a number");
}

TEST(CarmenLogParserTest, RejectsWrongOdomTokenCount) {
  EXPECT_EQ(ExpectError(ParseCarmenLine("ODOM 1 2 0 0 0 0 1 h")), "ODOM: expected 10 tokens, got 9");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ODOM")), "ODOM: expected 10 tokens, got 1");
}

TEST(CarmenLogParserTest, RejectsMalformedRobotLaser1) {
  const std::string tail = " 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0 0 0 0 55.5 h 55.75";
  EXPECT_EQ(ExpectError(ParseCarmenLine("ROBOTLASER1 0 1 2")),
            "ROBOTLASER1: expected at least 24 tokens, got 4");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ROBOTLASER1 0 -1.5 3 0.02 40 0.01 0 3 1 2")),
            "ROBOTLASER1: expected at least 27 tokens, got 11");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ROBOTLASER1 0 -1.5 3 0.02 40 0.01 0 2 1 2 2 10" + tail)),
            "ROBOTLASER1: expected 28 tokens, got 27");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ROBOTLASER1 0 -1.5 3 0.02 40 0.01 0 2 1 2 many" + tail)),
            "ROBOTLASER1: remission count \"many\" is not an integer");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ROBOTLASER1 0 nan 3 0.02 40 0.01 0 2 1 2 0" + tail)),
            "ROBOTLASER1: start_angle is not finite");
  EXPECT_EQ(ExpectError(ParseCarmenLine("ROBOTLASER1 0 -1.5 3 0.02 40 0.01 0 2 1 2 1 bright" + tail)),
            "ROBOTLASER1: remission 1 \"bright\" is not a number");
}

TEST(CarmenLogParserTest, OptionsValidate) {
  EXPECT_EQ(CarmenParserOptions{}.Validate(), "");
  CarmenParserOptions options;
  options.flaser_max_range_m = 0.0;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.max_readings = 0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf::carmen
