#include "daemon/live_view/foxglove_messages.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace wsdf::daemon {
namespace {

using nlohmann::json;

std::string Base64(const std::string& text) {
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  return Base64Encode(bytes);
}

TEST(Base64Encode, MatchesRfc4648TestVectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(PoseInFrameJson, IsThePlanarPoseWithARotationAboutZ) {
  PoseMessage pose;
  pose.sensor_stamp_ns = 1700000000123456789;
  pose.x_m = 1.5;
  pose.y_m = -2.0;
  pose.yaw_rad = M_PI / 2;
  const json message = json::parse(PoseInFrameJson(pose));
  EXPECT_EQ(message["timestamp"]["sec"], 1700000000);
  EXPECT_EQ(message["timestamp"]["nsec"], 123456789);
  EXPECT_EQ(message["frame_id"], "map");
  EXPECT_DOUBLE_EQ(message["pose"]["position"]["x"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(message["pose"]["position"]["y"].get<double>(), -2.0);
  EXPECT_DOUBLE_EQ(message["pose"]["position"]["z"].get<double>(), 0.0);
  EXPECT_NEAR(message["pose"]["orientation"]["z"].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(message["pose"]["orientation"]["w"].get<double>(), std::sqrt(0.5), 1e-12);
}

TEST(FrameTransformJson, NamesBothFramesAndANegativeStampIsZero) {
  const json message = json::parse(FrameTransformJson(-5, "map", "odom", Pose2D(1.0, 2.0, 0.0)));
  EXPECT_EQ(message["timestamp"]["sec"], 0);
  EXPECT_EQ(message["timestamp"]["nsec"], 0);
  EXPECT_EQ(message["parent_frame_id"], "map");
  EXPECT_EQ(message["child_frame_id"], "odom");
  EXPECT_DOUBLE_EQ(message["translation"]["y"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(message["rotation"]["w"].get<double>(), 1.0);
}

TEST(LaserScanJson, SendsNonHitsAsZeroAndTheAngleSpan) {
  LaserScan scan;
  scan.angle_min_rad = -1.0;
  scan.angle_increment_rad = 0.5;
  scan.range_max_m = 10.0f;
  scan.ranges_m = {1.23456f, std::numeric_limits<float>::quiet_NaN(), 10.0f, -1.0f, 2.0f};
  const json message = json::parse(LaserScanJson(0, "base_link", scan));
  EXPECT_EQ(message["frame_id"], "base_link");
  EXPECT_DOUBLE_EQ(message["start_angle"].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(message["end_angle"].get<double>(), 1.0);
  EXPECT_EQ(message["ranges"], json::parse("[1.235, 0.0, 0.0, 0.0, 2.0]"));
  EXPECT_TRUE(message["intensities"].is_array());
}

TEST(GridJson, DescribesOneByteCellsRowZeroAtTheOrigin) {
  LiveMapPicture picture;
  picture.width = 2;
  picture.height = 2;
  picture.resolution_m = 0.5;
  picture.origin_x_m = -1.0;
  picture.origin_y_m = 3.0;
  picture.cells = {0, 100, 50, 1};
  const json message = json::parse(GridJson(0, "map", picture));
  EXPECT_EQ(message["column_count"], 2);
  EXPECT_EQ(message["row_stride"], 2);
  EXPECT_EQ(message["cell_stride"], 1);
  EXPECT_DOUBLE_EQ(message["cell_size"]["x"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(message["pose"]["position"]["x"].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(message["pose"]["position"]["y"].get<double>(), 3.0);
  EXPECT_EQ(message["fields"], json::parse(R"([{"name":"occupancy","offset":0,"type":1}])"));
  EXPECT_EQ(message["data"], "AGQyAQ==");  // {0, 100, 50, 1}
}

TEST(PosesInFrameJson, ListsEveryPose) {
  const std::vector<Pose2D> poses = {Pose2D(0, 0, 0), Pose2D(1, 0, 0), Pose2D(1, 1, 0)};
  const json message = json::parse(PosesInFrameJson(0, "map", poses));
  ASSERT_EQ(message["poses"].size(), 3u);
  EXPECT_DOUBLE_EQ(message["poses"][2]["position"]["y"].get<double>(), 1.0);
}

}  // namespace
}  // namespace wsdf::daemon
