// wsdf-offline's RoboSense input: a synthesised RS-16 + CAN excerpt of the real CSAIL log and the real
// Helios-16P capture become scans through the daemon's sensor-to-scan stage.
#include "tools/offline/pcap_input.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tools/synth/recording_synthesis.h"

namespace wsdf {
namespace {

const std::filesystem::path kData(WSDF_TEST_DATA_DIR);
const std::filesystem::path kSource(WSDF_SOURCE_DIR);

class PcapInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("wsdf_pcap_input_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Scans 55..74 of mit-csail (the robot turns and drives ~1.5 m) as an RS-16 capture + CAN log.
  void Synthesise() {
    synth::SynthesisRequest request;
    request.carmen_log = kData / "carmen/mit-csail.clf";
    request.pcap = dir_ / "a.pcap";
    request.candump = dir_ / "a.log";
    request.can_map = kSource / "config/can/example.yaml";
    request.first_scan = 55;
    request.max_scans = 20;
    synth::SynthesisReport report;
    std::string error;
    ASSERT_TRUE(synth::SynthesiseRecording(request, &report, &error)) << error;
    carmen_ = carmen::ReadCarmenLog(request.carmen_log);
  }

  std::filesystem::path dir_;
  carmen::CarmenLog carmen_;
};

TEST_F(PcapInputTest, SynthesisedRecordingGivesDeskewedScansWithOdometry) {
  Synthesise();
  PcapInputRequest request{.pcap = dir_ / "a.pcap",
                           .candump = dir_ / "a.log",
                           .daemon_config = kSource / "config/wsdf-slamd.yaml"};
  std::string error;
  const std::optional<DaemonConfig> config = ResolvePcapInputConfig(request, &error);
  ASSERT_TRUE(config) << error;
  PcapInputReport report;
  const std::optional<carmen::CarmenLog> log = ReadPcapInput(request, *config, &report, &error);
  ASSERT_TRUE(log) << error;
  // 20 CARMEN scans over 3.9 s at 10 Hz: 41 rotations, each one frame and one scan.
  EXPECT_EQ(log->scans.size(), 41u);
  EXPECT_EQ(report.sensor_to_scan.deskewed_scans, 41u);
  EXPECT_EQ(report.sensor_to_scan.scans_without_odometry, 0u);
  EXPECT_EQ(report.can_out_of_order + report.candump_errors + report.lidar_out_of_order, 0u);
  EXPECT_GT(report.can_frames_read, 1400u);
  for (const carmen::CarmenScan& scan : log->scans) ASSERT_TRUE(scan.odometry_pose.has_value());
  // The integrated CAN odometry reproduces the log's: compare the motion between the first and last scans
  // with the CARMEN odometry between the scans nearest to them in time.
  const auto nearest = [&](double stamp_s) {
    const carmen::CarmenScan* best = &carmen_.scans.front();
    for (const carmen::CarmenScan& s : carmen_.scans)
      if (std::abs(s.ipc_timestamp_s - stamp_s) < std::abs(best->ipc_timestamp_s - stamp_s)) best = &s;
    return *best->odometry_pose;
  };
  const Pose2D motion = log->scans.front().odometry_pose->inverse() * *log->scans.back().odometry_pose;
  const Pose2D logged =
      nearest(log->scans.front().ipc_timestamp_s).inverse() * nearest(log->scans.back().ipc_timestamp_s);
  EXPECT_GT(logged.translation().norm(), 0.9);  // The robot moved: the comparison means something.
  EXPECT_NEAR(motion.translation().norm(), logged.translation().norm(), 0.15);
  EXPECT_NEAR(std::remainder(motion.yaw() - logged.yaw(), 2.0 * M_PI), 0.0, 0.15);
}

TEST_F(PcapInputTest, WithoutACandumpLogTheScansHaveNoOdometry) {
  Synthesise();
  PcapInputRequest request{.pcap = dir_ / "a.pcap"};
  std::string error;
  const std::optional<DaemonConfig> config = ResolvePcapInputConfig(request, &error);
  ASSERT_TRUE(config) << error;
  EXPECT_FALSE(config->can.enabled);
  PcapInputReport report;
  const std::optional<carmen::CarmenLog> log = ReadPcapInput(request, *config, &report, &error);
  ASSERT_TRUE(log) << error;
  EXPECT_EQ(log->scans.size(), 41u);
  EXPECT_EQ(report.sensor_to_scan.scans_without_odometry, 41u);
  EXPECT_FALSE(log->scans.front().odometry_pose.has_value());
}

TEST_F(PcapInputTest, RealHelios16pCapture) {
  PcapInputRequest request{.pcap = kData / "robosense/helios16p.pcap", .lidar_model = "helios16p"};
  std::string error;
  const std::optional<DaemonConfig> config = ResolvePcapInputConfig(request, &error);
  ASSERT_TRUE(config) << error;
  PcapInputReport report;
  const std::optional<carmen::CarmenLog> log = ReadPcapInput(request, *config, &report, &error);
  ASSERT_TRUE(log) << error;
  // Five rotations and a partial one (750 MSOP packets, one DIFOP): the partial frame is too sparse.
  EXPECT_EQ(report.lidar.msop_packets, 750u);
  EXPECT_EQ(log->scans.size(), 5u);
  EXPECT_EQ(report.sensor_to_scan.sparse_frames, 1u);
}

TEST_F(PcapInputTest, BadRequestsAreErrors) {
  std::string error;
  PcapInputRequest request{.pcap = kData / "robosense/helios16p.pcap", .candump = kData / "can/example.log"};
  EXPECT_FALSE(ResolvePcapInputConfig(request, &error));
  EXPECT_NE(error.find("CAN map"), std::string::npos) << error;
  request = {.pcap = kData / "robosense/helios16p.pcap", .lidar_model = "vlp16"};
  EXPECT_FALSE(ResolvePcapInputConfig(request, &error));
  request = {.pcap = kData / "robosense/helios16p.pcap", .daemon_config = dir_ / "missing.yaml"};
  EXPECT_FALSE(ResolvePcapInputConfig(request, &error));
  // The RS-16 decoder on a Helios capture: every MSOP packet is rejected, no scan.
  request = {.pcap = kData / "robosense/helios16p.pcap"};
  const std::optional<DaemonConfig> config = ResolvePcapInputConfig(request, &error);
  ASSERT_TRUE(config) << error;
  PcapInputReport report;
  EXPECT_FALSE(ReadPcapInput(request, *config, &report, &error));
  EXPECT_NE(error.find("no scan"), std::string::npos) << error;
  std::ofstream(dir_ / "garbage.pcap") << "not a capture";
  request.pcap = dir_ / "garbage.pcap";
  EXPECT_FALSE(ReadPcapInput(request, *config, &report, &error));
  EXPECT_NE(error, "");
}

}  // namespace
}  // namespace wsdf
