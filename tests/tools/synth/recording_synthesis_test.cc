#include "tools/synth/recording_synthesis.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace wsdf::synth {
namespace {

class RecordingSynthesisTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wsdf_synthesis_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
    request_.carmen_log = std::filesystem::path(WSDF_TEST_DATA_DIR) / "carmen/mit-csail.clf";
    request_.pcap = dir_ / "out.pcap";
    request_.candump = dir_ / "out.log";
    request_.can_map = std::filesystem::path(WSDF_SOURCE_DIR) / "config/can/example.yaml";
    request_.max_scans = 3;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Runs a request expected to fail; checks that nothing was written.
  std::string Fails() {
    SynthesisReport report;
    std::string error;
    EXPECT_FALSE(SynthesiseRecording(request_, &report, &error));
    EXPECT_FALSE(std::filesystem::exists(request_.pcap));
    EXPECT_FALSE(std::filesystem::exists(request_.candump));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()),
              static_cast<std::ptrdiff_t>(std::filesystem::exists(dir_ / "bad.clf") ? 1 : 0));
    return error;
  }

  std::filesystem::path dir_;
  SynthesisRequest request_;
};

TEST_F(RecordingSynthesisTest, WritesBothOutputs) {
  SynthesisReport report;
  std::string error;
  ASSERT_TRUE(SynthesiseRecording(request_, &report, &error)) << error;
  EXPECT_EQ(report.scans_used, 3u);
  EXPECT_GT(std::filesystem::file_size(request_.pcap), 0u);
  EXPECT_GT(std::filesystem::file_size(request_.candump), 0u);
}

TEST_F(RecordingSynthesisTest, MissingLogIsAnError) {
  request_.carmen_log = dir_ / "missing.clf";
  EXPECT_NE(Fails(), "");
}

TEST_F(RecordingSynthesisTest, MalformedLogIsAnError) {
  std::ofstream(dir_ / "bad.clf") << "FLASER 3 1.0 2.0\n";
  request_.carmen_log = dir_ / "bad.clf";
  EXPECT_NE(Fails(), "");
}

TEST_F(RecordingSynthesisTest, LogWithOneScanIsAnError) {
  request_.max_scans = 1;
  EXPECT_NE(Fails().find("fewer than two"), std::string::npos);
}

TEST_F(RecordingSynthesisTest, MissingCanMapIsAnError) {
  request_.can_map = dir_ / "missing.yaml";
  EXPECT_NE(Fails(), "");
}

TEST_F(RecordingSynthesisTest, InvalidRequestIsAnError) {
  request_.pcap.clear();
  EXPECT_NE(Fails(), "");
  request_.pcap = dir_ / "out.pcap";
  request_.lidar.rpm = 17;
  EXPECT_NE(Fails(), "");
}

TEST_F(RecordingSynthesisTest, UnwritableOutputIsAnError) {
  request_.pcap = dir_ / "no_such_dir" / "out.pcap";
  SynthesisReport report;
  std::string error;
  EXPECT_FALSE(SynthesiseRecording(request_, &report, &error));
  EXPECT_NE(error, "");
}

}  // namespace
}  // namespace wsdf::synth
