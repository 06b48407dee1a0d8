#include "daemon/files/tum_trajectory_file.h"

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "daemon/files/text_file_error.h"

namespace wsdf {
namespace {

constexpr double kPi = std::numbers::pi;

std::string ExpectLineError(std::string_view line) {
  std::string error;
  EXPECT_FALSE(ParseTumLine(line, &error).has_value()) << line;
  return error;
}

TEST(TumTrajectoryFileTest, FormatsOneLinePerPose) {
  const std::vector<StampedPose2D> poses = {{1134864629.895182, Pose2D(1.5, -2.25, kPi / 2)},
                                            {2.0, Pose2D()}};
  EXPECT_EQ(FormatTumTrajectory(poses),
            "1134864629.895182 1.500000 -2.250000 0 0 0 0.707106781 0.707106781\n"
            "2.000000 0.000000 0.000000 0 0 0 0.000000000 1.000000000\n");
}

TEST(TumTrajectoryFileTest, RoundTripsPoses) {
  std::vector<StampedPose2D> poses;
  for (int i = 0; i < 50; ++i) {
    poses.push_back({1000.0 + 0.25 * i, Pose2D(0.1 * i, -0.3 * i, -kPi + 0.13 * i)});
  }
  const std::vector<StampedPose2D> read = ParseTumTrajectory(FormatTumTrajectory(poses), "mem");
  ASSERT_EQ(read.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(read[i].stamp_s, poses[i].stamp_s, 1e-6);
    EXPECT_NEAR(read[i].pose.x(), poses[i].pose.x(), 1e-6);
    EXPECT_NEAR(read[i].pose.y(), poses[i].pose.y(), 1e-6);
    EXPECT_NEAR(NormalizeAngle(read[i].pose.yaw() - poses[i].pose.yaw()), 0.0, 1e-8);
  }
}

TEST(TumTrajectoryFileTest, WritesAndReadsAFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "wsdf_tum_trajectory_file_test.tum";
  const std::vector<StampedPose2D> poses = {{5.5, Pose2D(1, 2, 0.5)}};
  std::string error;
  ASSERT_TRUE(WriteTumTrajectory(path, poses, &error)) << error;
  const std::vector<StampedPose2D> read = ReadTumTrajectory(path);
  std::filesystem::remove(path);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_NEAR(read[0].pose.yaw(), 0.5, 1e-9);
}

TEST(TumTrajectoryFileTest, SkipsCommentsAndBlankLinesAndAcceptsUnnormalisedQuaternions) {
  const std::vector<StampedPose2D> read =
      ParseTumTrajectory("# timestamp tx ty tz qx qy qz qw\n\n  \n1 2 3 0.5 0 0 2 0\n", "mem");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_DOUBLE_EQ(read[0].stamp_s, 1.0);
  EXPECT_DOUBLE_EQ(read[0].pose.x(), 2.0);
  EXPECT_DOUBLE_EQ(read[0].pose.y(), 3.0);
  EXPECT_NEAR(std::abs(read[0].pose.yaw()), kPi, 1e-12);  // qz = 2, qw = 0: 180 deg about z.
}

TEST(TumTrajectoryFileTest, RejectsMalformedLines) {
  EXPECT_EQ(ExpectLineError("1 2 3 0 0 0 1"), "expected 8 values (stamp x y z qx qy qz qw), got 7");
  EXPECT_EQ(ExpectLineError("1 2 3 0 0 0 1 0 9"), "expected 8 values (stamp x y z qx qy qz qw), got 9");
  EXPECT_EQ(ExpectLineError("1 2 y 0 0 0 0 1"), "y \"y\" is not a finite number");
  EXPECT_EQ(ExpectLineError("nan 2 3 0 0 0 0 1"), "stamp \"nan\" is not a finite number");
  EXPECT_EQ(ExpectLineError("1 2 3 0 0 0 0 inf"), "qw \"inf\" is not a finite number");
  EXPECT_EQ(ExpectLineError("1 2 3 0 0 0 0 0"), "quaternion has zero or non-finite length");
  EXPECT_EQ(ExpectLineError("1 2 3 0 1e300 1e300 0 0"), "quaternion has zero or non-finite length");
}

TEST(TumTrajectoryFileTest, ReportsFileAndLineOfMalformedLine) {
  try {
    ParseTumTrajectory("# header\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 zero 1\n", "est.tum");
    FAIL() << "no exception";
  } catch (const TextFileError& e) {
    EXPECT_EQ(std::string(e.what()), "est.tum:3: qz \"zero\" is not a finite number");
    EXPECT_EQ(e.line(), 3u);
  }
}

TEST(TumTrajectoryFileTest, MissingFileIsAnError) {
  EXPECT_THROW(ReadTumTrajectory("/nonexistent/wsdf.tum"), TextFileError);
}

}  // namespace
}  // namespace wsdf
