#include "drivers/robosense/lidar_pcd_writer.h"

#include <gtest/gtest.h>

#include <sstream>

namespace wsdf {
namespace {

TEST(LidarPcdWriterTest, WritesAsciiPcdHeaderAndPoints) {
  LidarFrame frame;
  frame.points.push_back({1.5f, -2.25f, 0.125f, 42.0f, 7, 0.0f});
  frame.points.push_back({0.1f, 0.0f, -3.0f, 0.0f, 15, 5.55e-5f});
  std::ostringstream out;
  ASSERT_TRUE(WriteAsciiPcd(frame, out));
  const std::string expected =
      "# .PCD v0.7 - Point Cloud Data file format\n"
      "VERSION 0.7\n"
      "FIELDS x y z intensity ring time\n"
      "SIZE 4 4 4 4 2 4\n"
      "TYPE F F F F U F\n"
      "COUNT 1 1 1 1 1 1\n"
      "WIDTH 2\n"
      "HEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS 2\n"
      "DATA ascii\n"
      "1.5 -2.25 0.125 42 7 0\n"
      "0.1 0 -3 0 15 5.55e-05\n";
  EXPECT_EQ(out.str(), expected);
}

TEST(LidarPcdWriterTest, UnwritablePathIsAnError) {
  EXPECT_NE(WriteAsciiPcdFile(LidarFrame{}, "/nonexistent-dir/frame.pcd"), "");
}

}  // namespace
}  // namespace wsdf
