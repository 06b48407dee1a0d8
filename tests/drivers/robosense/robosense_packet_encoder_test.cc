#include "drivers/robosense/robosense_packet_encoder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "drivers/robosense/robosense_difop_decoder.h"
#include "drivers/robosense/robosense_msop_decoder.h"

namespace wsdf::robosense {
namespace {

MsopPacketContents SampleContents() {
  MsopPacketContents contents;
  using namespace std::chrono;
  contents.stamp = SensorTime(duration_cast<nanoseconds>(
      (sys_days{year{2023} / 8 / 3} + hours{3} + minutes{2} + seconds{46} + microseconds{681512})
          .time_since_epoch()));
  contents.temperature_c = -12.5f;
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    MsopBlockContents& block = contents.blocks[k];
    block.azimuth_cdeg = static_cast<std::uint16_t>((35900 + 40 * k) % 36000);  // Crosses 0 deg.
    for (std::size_t j = 0; j < kRecordsPerBlock; ++j) {
      block.distance_raw[j] =
          RoboSensePacketEncoder::DistanceToRaw(1.0 + 0.5 * static_cast<double>(j + k), 0.005);
      block.intensity[j] = static_cast<std::uint8_t>(j * 7 + k);
    }
  }
  return contents;
}

TEST(RoboSensePacketEncoderTest, Rs16MsopRoundTripsThroughTheDecoder) {
  const RoboSensePacketEncoder encoder(RoboSenseModel::kRs16);
  const MsopPacketContents contents = SampleContents();
  const auto packet = encoder.EncodeMsop(contents);
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(packet, &out), MsopError::kNone);
  ASSERT_EQ(out.points.size(), kPointsPerPacket);
  EXPECT_TRUE(out.sensor_stamp_valid);
  EXPECT_EQ(out.sensor_stamp, contents.stamp);
  EXPECT_FLOAT_EQ(out.temperature_c, -12.5f);
  const RoboSenseCalibration calibration = RoboSenseCalibration::Defaults(RoboSenseModel::kRs16);
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    EXPECT_EQ(out.block_azimuth_cdeg[k], contents.blocks[k].azimuth_cdeg);
    for (std::size_t j = 0; j < kRecordsPerBlock; ++j) {
      const LidarPoint& p = out.points[k * kRecordsPerBlock + j];
      const double distance_m = 1.0 + 0.5 * static_cast<double>(j + k);
      const double omega = calibration.vertical_deg[j % 16] * std::numbers::pi / 180.0;
      // Recover the distance from the point (undo the lens offset) and compare.
      const double rx = 0.03825;
      const double horizontal = std::hypot(static_cast<double>(p.x_m), static_cast<double>(p.y_m)) - rx;
      EXPECT_NEAR(std::hypot(horizontal, static_cast<double>(p.z_m)), distance_m, 1e-3) << k << "," << j;
      EXPECT_NEAR(p.z_m, distance_m * std::sin(omega), 1e-4);
      EXPECT_EQ(p.intensity, static_cast<float>(contents.blocks[k].intensity[j]));
    }
  }
}

TEST(RoboSensePacketEncoderTest, Rs16MsopHasSpecifiedBytes) {
  const auto packet = RoboSensePacketEncoder(RoboSenseModel::kRs16).EncodeMsop(SampleContents());
  EXPECT_EQ(packet[0], 0x55);
  EXPECT_EQ(packet[7], 0xA0);
  EXPECT_EQ(packet[20], 23);  // 2023
  EXPECT_EQ(packet[21], 8);
  EXPECT_EQ(packet[22], 3);
  EXPECT_EQ((packet[26] << 8) | packet[27], 681);  // ms
  EXPECT_EQ((packet[28] << 8) | packet[29], 512);  // us
  EXPECT_EQ(packet[42], 0xFF);
  EXPECT_EQ(packet[43], 0xEE);
  EXPECT_EQ((packet[44] << 8) | packet[45], 35900);
  EXPECT_EQ(packet[1246], 0x00);
  EXPECT_EQ(packet[1247], 0xFF);
}

TEST(RoboSensePacketEncoderTest, HeliosMsopRoundTripsTimestamp) {
  MsopPacketContents contents = SampleContents();
  const auto packet = RoboSensePacketEncoder(RoboSenseModel::kHelios16P).EncodeMsop(contents);
  RoboSenseMsopDecoder decoder(RoboSenseModel::kHelios16P);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(packet, &out), MsopError::kNone);
  EXPECT_EQ(out.sensor_stamp, contents.stamp);
}

TEST(RoboSensePacketEncoderTest, DifopRoundTripsForBothModels) {
  for (RoboSenseModel model : {RoboSenseModel::kRs16, RoboSenseModel::kHelios16P}) {
    DifopContents contents;
    contents.motor_rpm = 1200;
    contents.return_mode = ReturnMode::kDual;
    contents.calibration = RoboSenseCalibration::Defaults(model);
    contents.calibration.vertical_deg[0] = model == RoboSenseModel::kRs16 ? -14.9994 : 14.94;
    contents.serial_number = {1, 2, 3, 4, 5, 6};
    const auto packet = RoboSensePacketEncoder(model).EncodeDifop(contents);
    RoboSenseDeviceInfo info;
    ASSERT_EQ(RoboSenseDifopDecoder(model).Decode(packet, &info), DifopError::kNone);
    EXPECT_EQ(info.motor_rpm, 1200);
    EXPECT_EQ(info.return_mode, ReturnMode::kDual);
    EXPECT_EQ(info.serial_number, contents.serial_number);
    EXPECT_EQ(info.difop_port, 7788);
    ASSERT_TRUE(info.calibration.has_value());
    for (std::size_t i = 0; i < kLaserCount; ++i) {
      EXPECT_NEAR(info.calibration->vertical_deg[i], contents.calibration.vertical_deg[i], 1e-9);
      EXPECT_EQ(info.calibration->horizontal_cdeg[i], contents.calibration.horizontal_cdeg[i]);
    }
  }
}

TEST(RoboSensePacketEncoderTest, DistanceToRawRoundsAndSaturates) {
  EXPECT_EQ(RoboSensePacketEncoder::DistanceToRaw(8.01, 0.005), 1602);
  EXPECT_EQ(RoboSensePacketEncoder::DistanceToRaw(0.0, 0.005), 0);
  EXPECT_EQ(RoboSensePacketEncoder::DistanceToRaw(-1.0, 0.005), 0);
  EXPECT_EQ(RoboSensePacketEncoder::DistanceToRaw(std::nan(""), 0.005), 0);
  EXPECT_EQ(RoboSensePacketEncoder::DistanceToRaw(1000.0, 0.005), 65535);
}

}  // namespace
}  // namespace wsdf::robosense
