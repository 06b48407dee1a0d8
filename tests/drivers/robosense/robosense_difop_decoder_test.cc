#include "drivers/robosense/robosense_difop_decoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "robosense_test_util.h"

namespace wsdf::robosense {
namespace {

using Packet = std::vector<std::uint8_t>;

// A hand-built RS-16 DIFOP (PROTOCOLS.md §1.8–1.9).
Packet HandBuiltRs16Difop() {
  Packet p(1248, 0);
  const std::array<std::uint8_t, 8> id = {0xA5, 0xFF, 0x00, 0x5A, 0x11, 0x11, 0x55, 0x55};
  std::copy(id.begin(), id.end(), p.begin());
  p[8] = 0x02;  // 600 rpm.
  p[9] = 0x58;
  p[10] = 192, p[11] = 168, p[12] = 1, p[13] = 200;
  p[24] = 0x1A, p[25] = 0x2B;                                            // 6699
  p[26] = 0x1E, p[27] = 0x6C;                                            // 7788
  p[35] = 0xA0, p[34] = 0x8C;                                            // FOV end 36000.
  p[40] = 0x07, p[41] = 0x14, p[42] = 0x04, p[43] = 0x01, p[44] = 0xF0;  // Top firmware: 0.5 cm.
  p[300] = 0x01;                                                         // Strongest.
  for (int i = 0; i < 16; ++i) {
    const auto base = static_cast<std::size_t>(1165 + 3 * i);
    if (i == 0) {  // 00 3A 98 = 15000 = 1.5000 deg, downward for lasers 0..7.
      p[base] = 0x00, p[base + 1] = 0x3A, p[base + 2] = 0x98;
    } else if (i == 8) {  // 02 49 F0 = 150000 = 15.0000 deg, upward.
      p[base] = 0x02, p[base + 1] = 0x49, p[base + 2] = 0xF0;
    } else {  // 00 27 10 = 1.0000 deg.
      p[base] = 0x00, p[base + 1] = 0x27, p[base + 2] = 0x10;
    }
  }
  p[1246] = 0x0F;
  p[1247] = 0xF0;
  return p;
}

TEST(RoboSenseDifopDecoderTest, DecodesRs16Fields) {
  RoboSenseDeviceInfo info;
  ASSERT_EQ(RoboSenseDifopDecoder(RoboSenseModel::kRs16).Decode(HandBuiltRs16Difop(), &info),
            DifopError::kNone);
  EXPECT_EQ(info.motor_rpm, 600);
  EXPECT_EQ(info.lidar_ip, (std::array<std::uint8_t, 4>{192, 168, 1, 200}));
  EXPECT_EQ(info.msop_port, 6699);
  EXPECT_EQ(info.difop_port, 7788);
  EXPECT_EQ(info.fov_end_cdeg, 36000);
  EXPECT_EQ(info.return_mode, ReturnMode::kStrongest);
  EXPECT_DOUBLE_EQ(info.distance_unit_m, 0.005);
  ASSERT_TRUE(info.calibration.has_value());
  EXPECT_NEAR(info.calibration->vertical_deg[0], -1.5, 1e-12);
  EXPECT_NEAR(info.calibration->vertical_deg[1], -1.0, 1e-12);
  EXPECT_NEAR(info.calibration->vertical_deg[8], 15.0, 1e-12);
  EXPECT_NEAR(info.calibration->vertical_deg[9], 1.0, 1e-12);
  EXPECT_EQ(info.calibration->horizontal_cdeg[3], 0);
}

TEST(RoboSenseDifopDecoderTest, Rs16ReturnModeDual) {
  Packet p = HandBuiltRs16Difop();
  p[300] = 0x00;
  RoboSenseDeviceInfo info;
  ASSERT_EQ(RoboSenseDifopDecoder(RoboSenseModel::kRs16).Decode(p, &info), DifopError::kNone);
  EXPECT_EQ(info.return_mode, ReturnMode::kDual);
  p[300] = 0x02;
  ASSERT_EQ(RoboSenseDifopDecoder(RoboSenseModel::kRs16).Decode(p, &info), DifopError::kNone);
  EXPECT_EQ(info.return_mode, ReturnMode::kLast);
}

TEST(RoboSenseDifopDecoderTest, OldRs16FirmwareMeansCentimetreUnit) {
  Packet p = HandBuiltRs16Difop();
  p[41] = 0x55, p[42] = 0xAA, p[43] = 0x5A;
  RoboSenseDeviceInfo info;
  ASSERT_EQ(RoboSenseDifopDecoder(RoboSenseModel::kRs16).Decode(p, &info), DifopError::kNone);
  EXPECT_DOUBLE_EQ(info.distance_unit_m, 0.01);
  EXPECT_DOUBLE_EQ(Rs16DistanceUnitFromFirmware(0xE9, 0x01, 0x00), 0.01);
  EXPECT_DOUBLE_EQ(Rs16DistanceUnitFromFirmware(0x14, 0x04, 0x01), 0.005);
}

TEST(RoboSenseDifopDecoderTest, UnflashedRs16AnglesGiveNoCalibration) {
  Packet p = HandBuiltRs16Difop();
  for (std::size_t i = 1165; i < 1165 + 48; ++i) p[i] = 0xFF;
  RoboSenseDeviceInfo info;
  ASSERT_EQ(RoboSenseDifopDecoder(RoboSenseModel::kRs16).Decode(p, &info), DifopError::kNone);
  EXPECT_FALSE(info.calibration.has_value());
}

TEST(RoboSenseDifopDecoderTest, ImpossibleRs16AngleGivesNoCalibration) {
  Packet p = HandBuiltRs16Difop();
  p[1165 + 9] = 0x0F;  // Laser 3: 0x0F2710 = 99.0 deg.
  RoboSenseDeviceInfo info;
  ASSERT_EQ(RoboSenseDifopDecoder(RoboSenseModel::kRs16).Decode(p, &info), DifopError::kNone);
  EXPECT_FALSE(info.calibration.has_value());
}

TEST(RoboSenseDifopDecoderTest, RejectsWrongLengthHeaderAndReturnMode) {
  const RoboSenseDifopDecoder decoder(RoboSenseModel::kRs16);
  RoboSenseDeviceInfo info;
  Packet p = HandBuiltRs16Difop();
  EXPECT_EQ(decoder.Decode(std::span(p).first(1247), &info), DifopError::kWrongLength);
  EXPECT_EQ(decoder.Decode({}, &info), DifopError::kWrongLength);
  p[3] = 0x5B;
  EXPECT_EQ(decoder.Decode(p, &info), DifopError::kWrongHeader);
  p = HandBuiltRs16Difop();
  p[300] = 0x07;
  EXPECT_EQ(decoder.Decode(p, &info), DifopError::kUnknownReturnMode);
}

TEST(RoboSenseDifopDecoderTest, DecodesRealHelios16PDifop) {
  const auto packets = test_util::ReadCapture(test_util::DataPath("helios16p.pcap"));
  const auto difop =
      std::find_if(packets.begin(), packets.end(), [](const auto& p) { return p.port == 7788; });
  ASSERT_NE(difop, packets.end());
  RoboSenseDeviceInfo info;
  ASSERT_EQ(RoboSenseDifopDecoder(RoboSenseModel::kHelios16P).Decode(difop->payload, &info),
            DifopError::kNone);
  EXPECT_EQ(info.motor_rpm, 600);
  EXPECT_EQ(info.measured_rpm, 599);
  EXPECT_EQ(info.return_mode, ReturnMode::kStrongest);
  EXPECT_EQ(info.msop_port, 6699);
  EXPECT_EQ(info.difop_port, 7788);
  EXPECT_EQ(info.serial_number, (std::array<std::uint8_t, 6>{0x24, 0x10, 0xBA, 0xC9, 0xD5, 0x0B}));
  EXPECT_DOUBLE_EQ(info.distance_unit_m, 0.0025);
  ASSERT_TRUE(info.calibration.has_value());
  EXPECT_NEAR(info.calibration->vertical_deg[0], 14.94, 1e-9);
  EXPECT_NEAR(info.calibration->vertical_deg[15], -8.01, 1e-9);
  EXPECT_EQ(info.calibration->horizontal_cdeg[0], -405);
  EXPECT_EQ(info.calibration->horizontal_cdeg[1], 361);
}

TEST(RoboSenseDifopDecoderTest, HeliosUnflashedSignByteGivesNoCalibration) {
  const auto packets = test_util::ReadCapture(test_util::DataPath("helios16p.pcap"));
  auto difop = std::find_if(packets.begin(), packets.end(), [](const auto& p) { return p.port == 7788; });
  ASSERT_NE(difop, packets.end());
  Packet p = difop->payload;
  p[468 + 3 * 5] = 0xFF;
  RoboSenseDeviceInfo info;
  ASSERT_EQ(RoboSenseDifopDecoder(RoboSenseModel::kHelios16P).Decode(p, &info), DifopError::kNone);
  EXPECT_FALSE(info.calibration.has_value());
}

}  // namespace
}  // namespace wsdf::robosense
