#include "drivers/robosense/robosense_msop_decoder.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

namespace wsdf::robosense {
namespace {

using Packet = std::vector<std::uint8_t>;

// A hand-built RS-16 MSOP packet (PROTOCOLS.md §1.2), written byte by byte without the encoder.
Packet HandBuiltRs16Packet() {
  Packet p(1248, 0);
  const std::array<std::uint8_t, 8> id = {0x55, 0xAA, 0x05, 0x0A, 0x5A, 0xA5, 0x50, 0xA0};
  std::copy(id.begin(), id.end(), p.begin());
  // 2024-03-05 12:34:56, 789 ms, 12 us.
  const std::array<std::uint8_t, 10> ymd = {0x18, 0x03, 0x05, 0x0C, 0x22, 0x38, 0x03, 0x15, 0x00, 0x0C};
  std::copy(ymd.begin(), ymd.end(), p.begin() + 20);
  // 40.0 degC = 640 * 0.0625: low 5 bits 0 -> byte 38 = 0x00, high 7 bits 20 -> byte 39 = 0x14.
  p[38] = 0x00;
  p[39] = 0x14;
  for (int k = 0; k < 12; ++k) {
    const int base = 42 + 100 * k;
    const int azimuth = 9000 + 40 * k;  // 90.00 deg, +0.40 deg per block.
    p[static_cast<std::size_t>(base)] = 0xFF;
    p[static_cast<std::size_t>(base + 1)] = 0xEE;
    p[static_cast<std::size_t>(base + 2)] = static_cast<std::uint8_t>(azimuth >> 8);
    p[static_cast<std::size_t>(base + 3)] = static_cast<std::uint8_t>(azimuth & 0xFF);
  }
  // Block 0, record 0 (laser 0, -15 deg): raw 0x0642 = 1602 -> 8.01 m at 0.5 cm; intensity 0x64.
  p[46] = 0x06;
  p[47] = 0x42;
  p[48] = 0x64;
  // Block 0, record 17 (laser 1, second sequence): raw 0x0200 = 512 -> 2.56 m.
  p[46 + 3 * 17] = 0x02;
  p[47 + 3 * 17] = 0x00;
  p[1246] = 0x00;
  p[1247] = 0xFF;
  return p;
}

TEST(RoboSenseMsopDecoderTest, DecodesHandCheckedRs16Point) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(HandBuiltRs16Packet(), &out), MsopError::kNone);
  ASSERT_EQ(out.points.size(), 2u);  // Every other record is raw 0 = no return.
  const LidarPoint& p = out.points[0];
  // azimuth 90 deg, vertical -15 deg: x = 0, y = -(8.01 cos15 + Rx), z = 8.01 sin(-15).
  EXPECT_NEAR(p.x_m, 0.0, 1e-5);
  EXPECT_NEAR(p.y_m, -(8.01 * 0.9659258263 + 0.03825), 1e-5);
  EXPECT_NEAR(p.z_m, -8.01 * 0.2588190451, 1e-5);
  EXPECT_EQ(p.intensity, 100.0f);
  EXPECT_EQ(p.ring, 0);
  EXPECT_FLOAT_EQ(p.time_offset_s, 0.0f);
  EXPECT_EQ(out.dropped_out_of_range, 382u);
}

TEST(RoboSenseMsopDecoderTest, SecondSequenceGetsHalfTheBlockAzimuthStepAndItsFiringTime) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(HandBuiltRs16Packet(), &out), MsopError::kNone);
  const LidarPoint& p = out.points[1];
  // Record 17: 55.5 + 2.8 us; azimuth 9000 + floor(40 * 58.3 / 111) = 9021 -> 90.21 deg; laser 1 = -13 deg.
  EXPECT_NEAR(p.time_offset_s, 58.3e-6, 1e-9);
  const double azimuth_rad = 90.21 * 3.14159265358979 / 180.0;
  const double horizontal_m = 2.56 * 0.9743700648;
  EXPECT_NEAR(p.x_m, horizontal_m * std::cos(azimuth_rad) + 0.03825 * std::cos(azimuth_rad), 1e-5);
  EXPECT_NEAR(p.y_m, -horizontal_m * std::sin(azimuth_rad) - 0.03825 * std::sin(azimuth_rad), 1e-5);
  EXPECT_EQ(p.ring, 1);
}

TEST(RoboSenseMsopDecoderTest, DecodesYmdTimestampAsUtcAndTemperature) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(HandBuiltRs16Packet(), &out), MsopError::kNone);
  using namespace std::chrono;
  const auto expected = sys_days{year{2024} / 3 / 5} + hours{12} + minutes{34} + seconds{56} +
                        milliseconds{789} + microseconds{12};
  EXPECT_TRUE(out.sensor_stamp_valid);
  EXPECT_EQ(out.sensor_stamp.time_since_epoch(), duration_cast<nanoseconds>(expected.time_since_epoch()));
  EXPECT_FLOAT_EQ(out.temperature_c, 40.0f);
  EXPECT_NEAR(out.duration_s, 1.332e-3, 1e-12);
}

TEST(RoboSenseMsopDecoderTest, NegativeTemperatureUsesSignBit) {
  Packet p = HandBuiltRs16Packet();
  p[38] = 0x08;  // Low 5 bits = 1.
  p[39] = 0x80;  // Negative, high bits 0 -> -0.0625 degC.
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(p, &out), MsopError::kNone);
  EXPECT_FLOAT_EQ(out.temperature_c, -0.0625f);
}

TEST(RoboSenseMsopDecoderTest, InvalidCalendarTimestampIsFlaggedNotFatal) {
  Packet p = HandBuiltRs16Packet();
  p[21] = 13;  // Month 13.
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  EXPECT_EQ(decoder.Decode(p, &out), MsopError::kNone);
  EXPECT_FALSE(out.sensor_stamp_valid);
}

TEST(RoboSenseMsopDecoderTest, OlderFirmwareUnitDoublesTheDistance) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  MsopDecoderSettings settings = decoder.settings();
  settings.distance_unit_m = 0.01;
  decoder.SetSettings(settings);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(HandBuiltRs16Packet(), &out), MsopError::kNone);
  EXPECT_NEAR(out.points[0].z_m, -16.02 * 0.2588190451, 1e-5);
}

TEST(RoboSenseMsopDecoderTest, RangeFilterDropsNearPoints) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  MsopDecoderSettings settings = decoder.settings();
  settings.min_range_m = 3.0;
  decoder.SetSettings(settings);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(HandBuiltRs16Packet(), &out), MsopError::kNone);
  ASSERT_EQ(out.points.size(), 1u);
  EXPECT_EQ(out.points[0].ring, 0);
}

TEST(RoboSenseMsopDecoderTest, DualReturnUsesOneSequencePerBlock) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  MsopDecoderSettings settings = decoder.settings();
  settings.dual_return = true;
  decoder.SetSettings(settings);
  DecodedMsopPacket out;
  ASSERT_EQ(decoder.Decode(HandBuiltRs16Packet(), &out), MsopError::kNone);
  // Record 17 is laser 1's second return, fired 2.8 us after the block start.
  EXPECT_NEAR(out.points[1].time_offset_s, 2.8e-6, 1e-9);
  EXPECT_NEAR(out.block_offset_s[1], 55.5e-6, 1e-12);
  settings.keep_second_return = false;
  decoder.SetSettings(settings);
  ASSERT_EQ(decoder.Decode(HandBuiltRs16Packet(), &out), MsopError::kNone);
  EXPECT_EQ(out.points.size(), 1u);
}

TEST(RoboSenseMsopDecoderTest, RejectsShortPacket) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  const Packet p(100, 0x55);
  EXPECT_EQ(decoder.Decode(p, &out), MsopError::kWrongLength);
  EXPECT_TRUE(out.points.empty());
}

TEST(RoboSenseMsopDecoderTest, RejectsTruncatedAndOverlongPackets) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  Packet p = HandBuiltRs16Packet();
  p.pop_back();
  EXPECT_EQ(decoder.Decode(p, &out), MsopError::kWrongLength);
  p.push_back(0xFF);
  p.push_back(0x00);
  EXPECT_EQ(decoder.Decode(p, &out), MsopError::kWrongLength);
  EXPECT_EQ(decoder.Decode({}, &out), MsopError::kWrongLength);
}

TEST(RoboSenseMsopDecoderTest, RejectsWrongHeader) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  Packet p = HandBuiltRs16Packet();
  p[7] = 0xA1;
  EXPECT_EQ(decoder.Decode(p, &out), MsopError::kWrongHeader);
  // A Helios decoder rejects an RS-16 packet (different 4-byte id).
  RoboSenseMsopDecoder helios(RoboSenseModel::kHelios16P);
  EXPECT_EQ(helios.Decode(HandBuiltRs16Packet(), &out), MsopError::kWrongHeader);
}

TEST(RoboSenseMsopDecoderTest, RejectsBadBlockFlag) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  Packet p = HandBuiltRs16Packet();
  p[42 + 100 * 11 + 1] = 0xEF;
  EXPECT_EQ(decoder.Decode(p, &out), MsopError::kBadBlockFlag);
  EXPECT_TRUE(out.points.empty());
}

TEST(RoboSenseMsopDecoderTest, RejectsAzimuthBeyondOneTurn) {
  RoboSenseMsopDecoder decoder(RoboSenseModel::kRs16);
  DecodedMsopPacket out;
  Packet p = HandBuiltRs16Packet();
  p[42 + 100 * 3 + 2] = 0x8C;  // 0x8CA0 = 36000.
  p[42 + 100 * 3 + 3] = 0xA0;
  EXPECT_EQ(decoder.Decode(p, &out), MsopError::kBadAzimuth);
}

TEST(RoboSenseMsopDecoderTest, SettingsValidateRejectsNonsense) {
  MsopDecoderSettings settings;
  settings.min_range_m = 0.4;
  settings.max_range_m = 230.0;
  EXPECT_EQ(settings.Validate(), "");
  settings.max_range_m = 0.1;
  EXPECT_NE(settings.Validate(), "");
  settings.max_range_m = 230.0;
  settings.motor_rpm = 0.0;
  EXPECT_NE(settings.Validate(), "");
}

}  // namespace
}  // namespace wsdf::robosense
