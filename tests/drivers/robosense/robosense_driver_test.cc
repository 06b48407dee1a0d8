#include "drivers/robosense/robosense_driver.h"

#include <gtest/gtest.h>

#include <vector>

#include "drivers/robosense/robosense_packet_encoder.h"

namespace wsdf::robosense {
namespace {

// RS-16 packets for a steady 600 rpm turn: 24 sequences x 0.2 deg per packet, 1.332 ms apart.
class RoboSenseDriverTest : public ::testing::Test {
 protected:
  RoboSenseDriverTest() { Make({}); }

  void Make(const RoboSenseDriverOptions& options) {
    frames_.clear();
    driver_ = std::make_unique<RoboSenseDriver>(options,
                                                [this](LidarFrame&& f) { frames_.push_back(std::move(f)); });
  }

  RoboSensePacketEncoder::Packet Msop(int index, double distance_m = 10.0) const {
    MsopPacketContents contents;
    contents.stamp = SensorTimeFromSeconds(1700000000.0 + index * 1.332e-3);
    for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
      const int azimuth = (index * 12 + static_cast<int>(k)) * 40;
      contents.blocks[k].azimuth_cdeg = static_cast<std::uint16_t>(azimuth % 36000);
      contents.blocks[k].distance_raw.fill(RoboSensePacketEncoder::DistanceToRaw(distance_m, 0.005));
    }
    return encoder_.EncodeMsop(contents);
  }

  void Send(int index, std::uint16_t port = 6699) {
    driver_->OnPacket(port, Msop(index), SensorTimeFromSeconds(2000.0 + index * 1.332e-3));
  }

  RoboSensePacketEncoder encoder_{RoboSenseModel::kRs16};
  std::unique_ptr<RoboSenseDriver> driver_;
  std::vector<LidarFrame> frames_;
};

TEST_F(RoboSenseDriverTest, AssemblesOneFramePerTurn) {
  for (int i = 0; i <= 2 * 75; ++i) Send(i);  // 75 packets per turn at 4.8 deg per packet.
  ASSERT_EQ(frames_.size(), 2u);
  EXPECT_EQ(frames_[1].points.size(), 75u * kPointsPerPacket);
  EXPECT_EQ(driver_->stats().msop_packets, 151u);
  EXPECT_EQ(driver_->stats().frames, 2u);
}

TEST_F(RoboSenseDriverTest, HostTimeIsBackdatedByThePacketDuration) {
  for (int i = 0; i <= 75; ++i) Send(i);
  ASSERT_EQ(frames_.size(), 1u);
  EXPECT_NEAR(ToSeconds(frames_[0].stamp), 2000.0 - 1.332e-3, 1e-7);
}

TEST_F(RoboSenseDriverTest, EveryMsopPacketReportsItsHostAndPacketClocks) {
  std::vector<std::pair<SensorTime, SensorTime>> pairs;
  driver_->SetPacketClockCallback(
      [&pairs](SensorTime host, SensorTime packet) { pairs.emplace_back(host, packet); });
  for (int i = 0; i < 3; ++i) Send(i);
  driver_->OnPacket(6699, std::vector<std::uint8_t>(10, 0), SensorTimeFromSeconds(2000.0));  // rejected
  ASSERT_EQ(pairs.size(), 3u);
  // Host: the receive time minus the packet's duration (the first firing); packet: its YMD stamp (µs).
  const double duration_s = 2000.0 - ToSeconds(pairs[0].first);
  EXPECT_NEAR(duration_s, 1.332e-3, 1e-6);
  EXPECT_NEAR(ToSeconds(pairs[2].first), 2000.0 + 2 * 1.332e-3 - 1.332e-3, 1e-7);
  EXPECT_NEAR(ToSeconds(pairs[2].second), 1700000000.0 + 2 * 1.332e-3, 2e-6);
}

TEST_F(RoboSenseDriverTest, PacketTimeUsesTheYmdStamp) {
  RoboSenseDriverOptions options;
  options.time_source = TimeSource::kPacket;
  Make(options);
  for (int i = 0; i <= 75; ++i) Send(i);
  ASSERT_EQ(frames_.size(), 1u);
  EXPECT_NEAR(ToSeconds(frames_[0].stamp), 1700000000.0, 2e-6);
}

TEST_F(RoboSenseDriverTest, InvalidPacketTimeIsCountedAndDroppedUnderPacketClock) {
  RoboSenseDriverOptions options;
  options.time_source = TimeSource::kPacket;
  Make(options);
  auto packet = Msop(0);
  packet[21] = 0;  // Month 0.
  driver_->OnPacket(6699, packet, SensorTimeFromSeconds(1.0));
  EXPECT_EQ(driver_->stats().msop_bad_timestamp, 1u);
  EXPECT_EQ(driver_->stats().msop_packets, 0u);
}

TEST_F(RoboSenseDriverTest, MalformedPacketsAreCountedByKind) {
  auto packet = Msop(0);
  driver_->OnPacket(6699, std::span(packet).first(600), SensorTime{});
  auto wrong_header = packet;
  wrong_header[0] = 0x00;
  driver_->OnPacket(6699, wrong_header, SensorTime{});
  auto bad_flag = packet;
  bad_flag[142] = 0x00;
  driver_->OnPacket(6699, bad_flag, SensorTime{});
  driver_->OnPacket(7788, std::span(packet).first(10), SensorTime{});
  driver_->OnPacket(1234, packet, SensorTime{});
  const RoboSenseDriverStats stats = driver_->stats();
  EXPECT_EQ(stats.msop_wrong_length, 1u);
  EXPECT_EQ(stats.msop_wrong_header, 1u);
  EXPECT_EQ(stats.msop_bad_block_flag, 1u);
  EXPECT_EQ(stats.difop_rejected, 1u);
  EXPECT_EQ(stats.unknown_port, 1u);
  EXPECT_EQ(stats.msop_packets, 0u);
}

TEST_F(RoboSenseDriverTest, DifopSetsCalibrationReturnModeAndUnit) {
  DifopContents difop;
  difop.calibration = RoboSenseCalibration::Defaults(RoboSenseModel::kRs16);
  difop.calibration.vertical_deg[0] = -14.5;
  difop.return_mode = ReturnMode::kDual;
  difop.top_firmware = {0x00, 0x00, 0x00, 0x00, 0x00};  // Old firmware: 1 cm per LSB.
  const auto packet = encoder_.EncodeDifop(difop);
  driver_->OnPacket(7788, packet, SensorTime{});
  driver_->OnPacket(7788, packet, SensorTime{});
  const RoboSenseDriverStats stats = driver_->stats();
  EXPECT_EQ(stats.difop_packets, 2u);
  EXPECT_EQ(stats.calibration_updates, 1u);
  ASSERT_TRUE(driver_->device_info().has_value());
  EXPECT_EQ(driver_->device_info()->return_mode, ReturnMode::kDual);
  EXPECT_DOUBLE_EQ(driver_->calibration().vertical_deg[0], -14.5);
}

TEST_F(RoboSenseDriverTest, FileCalibrationWinsOverDifop) {
  RoboSenseCalibration file = RoboSenseCalibration::Defaults(RoboSenseModel::kRs16);
  file.vertical_deg[0] = -14.0;
  driver_ = std::make_unique<RoboSenseDriver>(RoboSenseDriverOptions{}, nullptr, file);
  DifopContents difop;
  difop.calibration = RoboSenseCalibration::Defaults(RoboSenseModel::kRs16);
  driver_->OnPacket(7788, encoder_.EncodeDifop(difop), SensorTime{});
  EXPECT_DOUBLE_EQ(driver_->calibration().vertical_deg[0], -14.0);
  EXPECT_EQ(driver_->stats().calibration_updates, 0u);
}

TEST_F(RoboSenseDriverTest, OptionsValidate) {
  RoboSenseDriverOptions options;
  EXPECT_EQ(options.Validate(), "");
  options.difop_port = options.msop_port;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.split_azimuth_deg = -1.0;
  EXPECT_NE(options.Validate(), "");
  options = {};
  options.min_range_m = 5.0;
  options.max_range_m = 1.0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf::robosense
