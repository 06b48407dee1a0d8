#include "drivers/carmen/carmen_log_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <zlib.h>

namespace wsdf::carmen {
namespace {

const std::filesystem::path kData = WSDF_TEST_DATA_DIR;

// A file in a fresh temporary directory, removed with the fixture.
class CarmenLogReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("carmen_reader_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& contents) {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << contents;
    return path;
  }
  std::filesystem::path WriteGz(const std::string& name, const std::string& contents) {
    const std::filesystem::path path = dir_ / name;
    gzFile file = gzopen(path.c_str(), "wb");
    EXPECT_NE(file, nullptr);
    EXPECT_EQ(gzwrite(file, contents.data(), static_cast<unsigned>(contents.size())),
              static_cast<int>(contents.size()));
    gzclose(file);
    return path;
  }

  std::filesystem::path dir_;
};

// A hand-made corrected-style log: scan 0 before any ODOM; after each scan the odometry is re-anchored.
const char* const kReanchoredLog =
    "# handmade\n"
    "FLASER 2 1 1 9 9 0 9 9 0 0.5 h 0.5\n"
    "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
    "FLASER 2 1 1 5 5 0 5 5 0 1.5 h 1.5\n"
    "ODOM 5 5 0 0 0 0 0 h 0\n"
    "NEFF 10\n"
    "ODOM 6 5 0 0 0 0 2.0 h 2.0\n"
    "ODOM 6 5 1.5707963267948966 0 0 0 2.5 h 2.5\n"
    "FLASER 2 1 1 10 10 0 10 10 0 3.0 h 3.0\n"
    "ODOM 10 10 0 0 0 0 0 h 0\n"
    "ODOM 10 11 0 0 0 0 3.5 h 3.5\n"
    "FLASER 2 1 1 8 8 2 8 8 2 4.0 h 4.0\n";

void ExpectPose(const std::optional<Pose2D>& pose, double x, double y, double yaw) {
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x(), x, 1e-12);
  EXPECT_NEAR(pose->y(), y, 1e-12);
  EXPECT_NEAR(pose->yaw(), yaw, 1e-12);
}

TEST_F(CarmenLogReaderTest, RecoversOdometryFromOdomIncrementsSkippingReanchoring) {
  const CarmenLog log = ReadCarmenLog(Write("reanchored.log", kReanchoredLog));
  EXPECT_EQ(log.odometry_source, CarmenLog::OdometrySource::kOdomMessages);
  ASSERT_EQ(log.scans.size(), 4u);
  EXPECT_FALSE(log.scans[0].odometry_pose.has_value());  // Before the first ODOM.
  ExpectPose(log.scans[1].odometry_pose, 0, 0, 0);
  ExpectPose(log.scans[2].odometry_pose, 1, 0, std::numbers::pi / 2);
  // (0, 1) forward-left in a frame turned by 90 deg is (-1, 0) in the odometry frame.
  ExpectPose(log.scans[3].odometry_pose, 0, 0, std::numbers::pi / 2);
  ExpectPose(log.scans[3].logged_pose, 8, 8, 2);
  EXPECT_EQ(log.lines, 12u);
  EXPECT_EQ(log.skipped_lines, 2u);
  EXPECT_EQ(log.odom_messages, 6u);
  EXPECT_EQ(log.reanchored_odom_messages, 2u);
}

TEST_F(CarmenLogReaderTest, OdometryModeSelectsTheSource) {
  const std::filesystem::path path = Write("reanchored.log", kReanchoredLog);
  CarmenReaderOptions options;
  options.odometry = CarmenOdometryMode::kLaser;
  const CarmenLog laser = ReadCarmenLog(path, options);
  EXPECT_EQ(laser.odometry_source, CarmenLog::OdometrySource::kLaserMessage);
  ExpectPose(laser.scans[3].odometry_pose, 8, 8, 2);
  options.odometry = CarmenOdometryMode::kNone;
  const CarmenLog none = ReadCarmenLog(path, options);
  EXPECT_EQ(none.odometry_source, CarmenLog::OdometrySource::kNone);
  EXPECT_FALSE(none.scans[3].odometry_pose.has_value());
}

TEST_F(CarmenLogReaderTest, AutoUsesLaserOdometryWithoutOdomLines) {
  const CarmenLog log = ReadCarmenLog(Write("flaser.log", "FLASER 2 1 1 9 9 0 3 4 0.5 0.5 h 0.5\n"));
  EXPECT_EQ(log.odometry_source, CarmenLog::OdometrySource::kLaserMessage);
  ExpectPose(log.scans[0].odometry_pose, 3, 4, 0.5);
  ExpectPose(log.scans[0].logged_pose, 9, 9, 0);
}

TEST_F(CarmenLogReaderTest, CountsNonMonotonicStampsWithoutFailing) {
  const CarmenLog log = ReadCarmenLog(Write("back.log",
                                            "FLASER 1 1 0 0 0 0 0 0 5.0 h 5.0\n"
                                            "FLASER 1 1 0 0 0 0 0 0 4.0 h 4.0\n"
                                            "FLASER 1 1 0 0 0 0 0 0 6.0 h 6.0\n"));
  EXPECT_EQ(log.scans.size(), 3u);
  EXPECT_EQ(log.non_monotonic_stamps, 1u);
}

TEST_F(CarmenLogReaderTest, ReportsFileAndLineOfABrokenLine) {
  const std::filesystem::path path = Write("broken.clf",
                                           "# ok\n"
                                           "FLASER 3 1 2 3 0 0 0 0 0 0 1 h 1\n"
                                           "FLASER 3 1 2 0 0 0 0 0 0 1 h 1\n");
  try {
    ReadCarmenLog(path);
    FAIL() << "no exception";
  } catch (const CarmenLogError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":3: FLASER: expected 14 tokens, got 13");
    EXPECT_EQ(e.line(), 3u);
  }
}

TEST_F(CarmenLogReaderTest, ReadsGzipCompressedLogs) {
  const CarmenLog log = ReadCarmenLog(WriteGz("small.log.gz", kReanchoredLog));
  EXPECT_TRUE(log.gzip_compressed);
  EXPECT_EQ(log.scans.size(), 4u);
  EXPECT_FALSE(ReadCarmenLog(Write("small.log", kReanchoredLog)).gzip_compressed);
}

TEST_F(CarmenLogReaderTest, ReportsBrokenLineInGzipLog) {
  const std::filesystem::path path =
      WriteGz("broken.log.gz", "ODOM 0 0 0 0 0 0 1 h 1\nODOM 0 0 x 0 0 0 1 h 1\n");
  EXPECT_THROW(
      {
        try {
          ReadCarmenLog(path);
        } catch (const CarmenLogError& e) {
          EXPECT_EQ(std::string(e.what()), path.string() + ":2: ODOM: theta \"x\" is not a number");
          throw;
        }
      },
      CarmenLogError);
}

TEST_F(CarmenLogReaderTest, RejectsTruncatedGzipStream) {
  std::ifstream in(kData / "carmen-corrected" / "aces-corrected.log.gz", std::ios::binary);
  std::string bytes(20000, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  const std::filesystem::path path = Write("truncated.log.gz", bytes);
  try {
    ReadCarmenLog(path);
    FAIL() << "no exception";
  } catch (const CarmenLogError& e) {
    EXPECT_GT(e.line(), 1u);
    EXPECT_NE(std::string(e.what()).find("read error"), std::string::npos) << e.what();
  }
}

TEST_F(CarmenLogReaderTest, RejectsMissingFile) {
  try {
    ReadCarmenLog(dir_ / "missing.clf");
    FAIL() << "no exception";
  } catch (const CarmenLogError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "missing.clf").string() + ": cannot open: not a regular file");
    EXPECT_EQ(e.line(), 0u);
  }
}

TEST_F(CarmenLogReaderTest, RejectsInvalidOptions) {
  CarmenReaderOptions options;
  options.parser.max_readings = 0;
  EXPECT_THROW(ReadCarmenLog(Write("a.log", ""), options), CarmenLogError);
}

TEST(CarmenOdometryModeTest, ParsesNames) {
  EXPECT_EQ(ParseCarmenOdometryMode("auto"), CarmenOdometryMode::kAuto);
  EXPECT_EQ(ParseCarmenOdometryMode("laser"), CarmenOdometryMode::kLaser);
  EXPECT_EQ(ParseCarmenOdometryMode("odom"), CarmenOdometryMode::kOdom);
  EXPECT_EQ(ParseCarmenOdometryMode("none"), CarmenOdometryMode::kNone);
  EXPECT_EQ(ParseCarmenOdometryMode("ODOM"), std::nullopt);
}

}  // namespace
}  // namespace wsdf::carmen
