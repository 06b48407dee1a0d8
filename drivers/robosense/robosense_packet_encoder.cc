#include "drivers/robosense/robosense_packet_encoder.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "drivers/robosense/byte_order.h"

namespace wsdf::robosense {
namespace {

constexpr std::array<std::uint8_t, 8> kDifopId = {0xA5, 0xFF, 0x00, 0x5A, 0x11, 0x11, 0x55, 0x55};

void WriteTemperature(float celsius, RoboSensePacketEncoder::Packet* packet) {
  const auto magnitude = static_cast<unsigned>(std::min(4095.0f, std::round(std::abs(celsius) / 0.0625f)));
  (*packet)[38] = static_cast<std::uint8_t>((magnitude & 0x1F) << 3);
  (*packet)[39] = static_cast<std::uint8_t>(((magnitude >> 5) & 0x7F) | (celsius < 0.0f ? 0x80 : 0x00));
}

std::uint8_t ReturnModeByte(RoboSenseModel model, ReturnMode mode) {
  const bool rs16 = model == RoboSenseModel::kRs16;
  switch (mode) {
    case ReturnMode::kDual:
      return 0x00;
    case ReturnMode::kStrongest:
      return rs16 ? 0x01 : 0x04;
    case ReturnMode::kLast:
      return rs16 ? 0x02 : 0x05;
    case ReturnMode::kNearest:
      return rs16 ? 0x01 : 0x06;  // The RS-16 has no "nearest".
  }
  return 0x01;
}

void WriteSignedCdeg(std::span<std::uint8_t> bytes, std::size_t offset, std::int32_t cdeg) {
  bytes[offset] = static_cast<std::uint8_t>(cdeg < 0 ? 1 : 0);
  WriteU16Be(bytes, offset + 1, static_cast<std::uint16_t>(std::min(65535, std::abs(cdeg))));
}

}  // namespace

std::uint16_t RoboSensePacketEncoder::DistanceToRaw(double distance_m, double unit_m) {
  if (!(distance_m > 0.0) || !(unit_m > 0.0)) return 0;
  return static_cast<std::uint16_t>(std::min(65535.0, std::round(distance_m / unit_m)));
}

void RoboSensePacketEncoder::WriteTimestamp(SensorTime stamp, Packet* packet) const {
  using namespace std::chrono;
  const auto micros_since_epoch = floor<microseconds>(stamp.time_since_epoch());
  const sys_time<microseconds> utc{micros_since_epoch};
  std::span<std::uint8_t> bytes(*packet);
  if (model_ == RoboSenseModel::kHelios16P) {
    const auto seconds = floor<std::chrono::seconds>(micros_since_epoch);
    WriteUnsignedBe(bytes, 20, 6, static_cast<std::uint64_t>(std::max<std::int64_t>(0, seconds.count())));
    WriteUnsignedBe(bytes, 26, 4, static_cast<std::uint64_t>((micros_since_epoch - seconds).count()));
    return;
  }
  const auto day = floor<days>(utc);
  const year_month_day date{day};
  const hh_mm_ss<microseconds> time{utc - day};
  const auto sub_second = time.subseconds().count();
  bytes[20] = static_cast<std::uint8_t>(std::clamp(static_cast<int>(date.year()) - 2000, 0, 255));
  bytes[21] = static_cast<std::uint8_t>(static_cast<unsigned>(date.month()));
  bytes[22] = static_cast<std::uint8_t>(static_cast<unsigned>(date.day()));
  bytes[23] = static_cast<std::uint8_t>(time.hours().count());
  bytes[24] = static_cast<std::uint8_t>(time.minutes().count());
  bytes[25] = static_cast<std::uint8_t>(time.seconds().count());
  WriteU16Be(bytes, 26, static_cast<std::uint16_t>(sub_second / 1000));
  WriteU16Be(bytes, 28, static_cast<std::uint16_t>(sub_second % 1000));
}

RoboSensePacketEncoder::Packet RoboSensePacketEncoder::EncodeMsop(const MsopPacketContents& contents) const {
  Packet packet{};
  const RoboSenseModelConstants& constants = ModelConstants(model_);
  std::copy_n(constants.msop_id.begin(), constants.msop_id_bytes, packet.begin());
  WriteTimestamp(contents.stamp, &packet);
  WriteTemperature(contents.temperature_c, &packet);
  std::span<std::uint8_t> bytes(packet);
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    const std::size_t base = 42 + 100 * k;
    const MsopBlockContents& block = contents.blocks[k];
    packet[base] = 0xFF;
    packet[base + 1] = 0xEE;
    WriteU16Be(bytes, base + 2, block.azimuth_cdeg);
    for (std::size_t j = 0; j < kRecordsPerBlock; ++j) {
      WriteU16Be(bytes, base + 4 + 3 * j, block.distance_raw[j]);
      packet[base + 6 + 3 * j] = block.intensity[j];
    }
  }
  packet[1246] = 0x00;
  packet[1247] = 0xFF;
  return packet;
}

void RoboSensePacketEncoder::WriteDifopAngles(const RoboSenseCalibration& calibration, Packet* packet) const {
  std::span<std::uint8_t> bytes(*packet);
  for (std::size_t i = 0; i < kLaserCount; ++i) {
    if (model_ == RoboSenseModel::kRs16) {
      const auto magnitude =
          static_cast<std::uint64_t>(std::lround(std::abs(calibration.vertical_deg[i]) * 1e4));
      WriteUnsignedBe(bytes, 1165 + 3 * i, 3, magnitude);
    } else {
      WriteSignedCdeg(bytes, 468 + 3 * i,
                      static_cast<std::int32_t>(std::lround(calibration.vertical_deg[i] * 100.0)));
      WriteSignedCdeg(bytes, 564 + 3 * i, calibration.horizontal_cdeg[i]);
    }
  }
}

RoboSensePacketEncoder::Packet RoboSensePacketEncoder::EncodeDifop(const DifopContents& contents) const {
  Packet packet{};
  std::span<std::uint8_t> bytes(packet);
  std::copy(kDifopId.begin(), kDifopId.end(), packet.begin());
  WriteU16Be(bytes, 8, contents.motor_rpm);
  std::copy(contents.lidar_ip.begin(), contents.lidar_ip.end(), packet.begin() + 10);
  std::copy(contents.host_ip.begin(), contents.host_ip.end(), packet.begin() + 14);
  std::copy(contents.mac.begin(), contents.mac.end(), packet.begin() + 18);
  const bool rs16 = model_ == RoboSenseModel::kRs16;
  WriteU16Be(bytes, 24, contents.msop_port);
  WriteU16Be(bytes, rs16 ? 26 : 28, contents.difop_port);
  WriteU16Be(bytes, 32, contents.fov_start_cdeg);
  WriteU16Be(bytes, 34, contents.fov_end_cdeg);
  std::copy(contents.top_firmware.begin(), contents.top_firmware.end(), packet.begin() + 40);
  std::copy(contents.bottom_firmware.begin(), contents.bottom_firmware.end(), packet.begin() + 45);
  std::copy(contents.serial_number.begin(), contents.serial_number.end(), packet.begin() + 292);
  packet[300] = ReturnModeByte(model_, contents.return_mode);
  WriteDifopAngles(contents.calibration, &packet);
  packet[1246] = 0x0F;
  packet[1247] = 0xF0;
  return packet;
}

}  // namespace wsdf::robosense
