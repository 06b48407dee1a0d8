#include "drivers/robosense/robosense_msop_decoder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "drivers/robosense/byte_order.h"

namespace wsdf::robosense {
namespace {

constexpr std::size_t kTimestampOffset = 20;
constexpr std::size_t kTemperatureOffset = 38;
constexpr std::size_t kFirstBlockOffset = 42;
constexpr std::size_t kBlockBytes = 100;
constexpr std::size_t kRecordBytes = 3;
constexpr std::int32_t kMaxBlockAzimuthStepCdeg = 100;  // Larger steps are gaps or blind zones.

/// cos/sin of every 0.01° of a turn, single precision (the packets' own resolution).
struct TrigTable {
  std::array<float, kCentidegreesPerTurn> cos{};
  std::array<float, kCentidegreesPerTurn> sin{};
  TrigTable() {
    for (std::size_t i = 0; i < cos.size(); ++i) {
      const double rad = static_cast<double>(i) * 0.01 * std::numbers::pi / 180.0;
      cos[i] = static_cast<float>(std::cos(rad));
      sin[i] = static_cast<float>(std::sin(rad));
    }
  }
};

const TrigTable& Trig() {
  static const TrigTable table;
  return table;
}

std::size_t WrapCdeg(std::int32_t angle_cdeg) {
  const std::int32_t wrapped = angle_cdeg % kCentidegreesPerTurn;
  return static_cast<std::size_t>(wrapped < 0 ? wrapped + kCentidegreesPerTurn : wrapped);
}

// RS-16 "YMD" timestamp (§1.2), interpreted as UTC. False if a field is out of range.
bool DecodeYmd(std::span<const std::uint8_t> bytes, SensorTime* stamp) {
  const unsigned month = bytes[1], day = bytes[2], hour = bytes[3], minute = bytes[4], second = bytes[5];
  const unsigned millis = ReadU16Be(bytes, 6), micros = ReadU16Be(bytes, 8);
  const std::chrono::year_month_day date{std::chrono::year{2000 + bytes[0]}, std::chrono::month{month},
                                         std::chrono::day{day}};
  if (!date.ok() || hour > 23 || minute > 59 || second > 59 || millis > 999 || micros > 999) return false;
  const std::chrono::sys_days days{date};
  *stamp = SensorTime(days.time_since_epoch() + std::chrono::hours(hour) + std::chrono::minutes(minute) +
                      std::chrono::seconds(second) + std::chrono::milliseconds(millis) +
                      std::chrono::microseconds(micros));
  return true;
}

// Helios-16P "UTC" timestamp (§1.15): 6-byte BE seconds + 4-byte BE microseconds.
bool DecodeUtc(std::span<const std::uint8_t> bytes, SensorTime* stamp) {
  const std::uint64_t seconds = ReadUnsignedBe(bytes, 0, 6);
  const std::uint64_t micros = ReadUnsignedBe(bytes, 6, 4);
  if (micros >= 1000000 || seconds > (std::uint64_t{1} << 33)) return false;
  *stamp = SensorTime(std::chrono::seconds(static_cast<std::int64_t>(seconds)) +
                      std::chrono::microseconds(static_cast<std::int64_t>(micros)));
  return true;
}

// §1.2: byte 38 bits 7..3 = low 5 bits, byte 39 bit 7 = sign, bits 6..0 = high 7 bits; 0.0625 °C.
float DecodeTemperature(std::uint8_t low_byte, std::uint8_t high_byte) {
  const int magnitude = ((high_byte & 0x7F) << 5) | (low_byte >> 3);
  const float celsius = static_cast<float>(magnitude) * 0.0625f;
  return (high_byte & 0x80) != 0 ? -celsius : celsius;
}

}  // namespace

std::string_view MsopErrorName(MsopError error) {
  switch (error) {
    case MsopError::kNone:
      return "ok";
    case MsopError::kWrongLength:
      return "wrong length";
    case MsopError::kWrongHeader:
      return "wrong header";
    case MsopError::kBadBlockFlag:
      return "bad block flag";
    case MsopError::kBadAzimuth:
      return "azimuth out of range";
  }
  return "unknown";
}

std::string MsopDecoderSettings::Validate() const {
  if (!(distance_unit_m >= 0.0 && distance_unit_m <= 0.1)) return "distance_unit_m must be in [0, 0.1]";
  if (!(min_range_m >= 0.0)) return "min_range_m must be >= 0";
  if (!(max_range_m > min_range_m)) return "max_range_m must be > min_range_m";
  if (!(motor_rpm > 0.0 && motor_rpm <= 3000.0)) return "motor_rpm must be in (0, 3000]";
  return {};
}

RoboSenseMsopDecoder::RoboSenseMsopDecoder(RoboSenseModel model)
    : constants_(ModelConstants(model)), calibration_(RoboSenseCalibration::Defaults(model)) {
  settings_.min_range_m = constants_.min_valid_range_m;
  settings_.max_range_m = constants_.max_valid_range_m;
  UpdateDerived();
}

void RoboSenseMsopDecoder::SetCalibration(const RoboSenseCalibration& calibration) {
  calibration_ = calibration;
  UpdateDerived();
}

void RoboSenseMsopDecoder::SetSettings(const MsopDecoderSettings& settings) {
  settings_ = settings;
  UpdateDerived();
}

void RoboSenseMsopDecoder::UpdateDerived() {
  rings_ = calibration_.Rings();
  for (std::size_t laser = 0; laser < kLaserCount; ++laser) {
    const double rad = calibration_.vertical_deg[laser] * std::numbers::pi / 180.0;
    cos_vertical_[laser] = static_cast<float>(std::cos(rad));
    sin_vertical_[laser] = static_cast<float>(std::sin(rad));
  }
  const bool dual = settings_.dual_return;
  const double block_duration_us = dual ? constants_.sequence_us : constants_.single_block_duration_us;
  const double azimuth_span_us = dual ? constants_.sequence_us : constants_.single_block_azimuth_span_us;
  for (std::size_t j = 0; j < kRecordsPerBlock; ++j) {
    const double firing_us = constants_.firing_us[dual ? j % kLaserCount : j];
    // Single precision as rs_driver, so that floor() lands on the same 0.01° as the reference.
    azimuth_fraction_[j] = static_cast<float>(firing_us) / static_cast<float>(azimuth_span_us);
    record_offset_s_[j] = firing_us * 1e-6;
  }
  block_step_s_ = block_duration_us * 1e-6;
  const double turns_per_s = settings_.motor_rpm / 60.0;
  nominal_azimuth_step_cdeg_ =
      static_cast<std::int32_t>(std::lround(kCentidegreesPerTurn * turns_per_s * block_duration_us * 1e-6));
  distance_unit_m_ = settings_.distance_unit_m > 0.0 ? settings_.distance_unit_m : constants_.distance_unit_m;
}

MsopError RoboSenseMsopDecoder::CheckPacket(std::span<const std::uint8_t> bytes) const {
  if (bytes.size() != kPacketBytes) return MsopError::kWrongLength;
  if (!std::equal(constants_.msop_id.begin(),
                  constants_.msop_id.begin() + static_cast<std::ptrdiff_t>(constants_.msop_id_bytes),
                  bytes.begin())) {
    return MsopError::kWrongHeader;
  }
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    const std::size_t base = kFirstBlockOffset + k * kBlockBytes;
    if (bytes[base] != 0xFF || bytes[base + 1] != 0xEE) return MsopError::kBadBlockFlag;
    if (ReadU16Be(bytes, base + 2) >= kCentidegreesPerTurn) return MsopError::kBadAzimuth;
  }
  return MsopError::kNone;
}

void RoboSenseMsopDecoder::DecodeHeader(std::span<const std::uint8_t> bytes, DecodedMsopPacket* out) const {
  const auto stamp_bytes = bytes.subspan(kTimestampOffset, 10);
  out->sensor_stamp_valid = constants_.model == RoboSenseModel::kRs16
                                ? DecodeYmd(stamp_bytes, &out->sensor_stamp)
                                : DecodeUtc(stamp_bytes, &out->sensor_stamp);
  out->temperature_c = DecodeTemperature(bytes[kTemperatureOffset], bytes[kTemperatureOffset + 1]);
  out->duration_s = block_step_s_ * static_cast<double>(kBlocksPerPacket);
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    out->block_azimuth_cdeg[k] = ReadU16Be(bytes, kFirstBlockOffset + k * kBlockBytes + 2);
  }
}

MsopError RoboSenseMsopDecoder::Decode(std::span<const std::uint8_t> bytes, DecodedMsopPacket* out) const {
  out->points.clear();
  out->dropped_out_of_range = 0;
  out->block_first_point.fill(0);
  const MsopError error = CheckPacket(bytes);
  if (error != MsopError::kNone) return error;
  DecodeHeader(bytes, out);
  out->points.reserve(kPointsPerPacket);
  double block_offset_s = 0.0;
  const double turns_per_s = settings_.motor_rpm / 60.0;
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    std::int32_t step = nominal_azimuth_step_cdeg_;
    double next_offset_s = block_offset_s + block_step_s_;
    if (k + 1 < kBlocksPerPacket) {
      std::int32_t diff = out->block_azimuth_cdeg[k + 1] - out->block_azimuth_cdeg[k];
      if (diff < 0) diff += kCentidegreesPerTurn;
      if (diff <= kMaxBlockAzimuthStepCdeg) {
        step = diff;
      } else {  // FOV blind zone: the time step follows the azimuth actually skipped.
        next_offset_s = block_offset_s + diff / (kCentidegreesPerTurn * turns_per_s);
      }
    }
    out->block_first_point[k] = static_cast<std::uint32_t>(out->points.size());
    out->block_offset_s[k] = block_offset_s;
    DecodeBlock(bytes, k, step, block_offset_s, out);
    block_offset_s = next_offset_s;
  }
  out->block_first_point[kBlocksPerPacket] = static_cast<std::uint32_t>(out->points.size());
  return MsopError::kNone;
}

void RoboSenseMsopDecoder::DecodeBlock(std::span<const std::uint8_t> bytes, std::size_t block,
                                       std::int32_t azimuth_step, double block_offset_s,
                                       DecodedMsopPacket* out) const {
  const TrigTable& trig = Trig();
  const std::size_t base = kFirstBlockOffset + block * kBlockBytes;
  const std::int32_t block_azimuth = out->block_azimuth_cdeg[block];
  const auto unit = static_cast<float>(distance_unit_m_);
  const auto min_range = static_cast<float>(settings_.min_range_m);
  const auto max_range = static_cast<float>(settings_.max_range_m);
  const auto rx = static_cast<float>(constants_.lens_rx_m);
  const auto rz = static_cast<float>(constants_.lens_rz_m);
  const std::size_t records =
      settings_.dual_return && !settings_.keep_second_return ? kLaserCount : kRecordsPerBlock;
  for (std::size_t j = 0; j < records; ++j) {
    const std::size_t record = base + 4 + j * kRecordBytes;
    const float distance_m = static_cast<float>(ReadU16Be(bytes, record)) * unit;
    if (!(distance_m >= min_range && distance_m <= max_range)) {
      ++out->dropped_out_of_range;
      continue;
    }
    const std::size_t laser = j % kLaserCount;
    const std::int32_t raw_azimuth =
        block_azimuth + static_cast<std::int32_t>(static_cast<float>(azimuth_step) * azimuth_fraction_[j]);
    const std::size_t alpha0 = WrapCdeg(raw_azimuth);
    const std::size_t alpha = WrapCdeg(raw_azimuth + calibration_.horizontal_cdeg[laser]);
    const float horizontal_m = distance_m * cos_vertical_[laser];
    LidarPoint& point = out->points.emplace_back();
    point.x_m = horizontal_m * trig.cos[alpha] + rx * trig.cos[alpha0];
    point.y_m = -horizontal_m * trig.sin[alpha] - rx * trig.sin[alpha0];
    point.z_m = distance_m * sin_vertical_[laser] + rz;
    point.intensity = static_cast<float>(bytes[record + 2]);
    point.ring = rings_[laser];
    point.time_offset_s = static_cast<float>(block_offset_s + record_offset_s_[j]);
  }
}

}  // namespace wsdf::robosense
