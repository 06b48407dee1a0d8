#include "drivers/robosense/robosense_difop_decoder.h"

#include <algorithm>
#include <array>
#include <optional>

#include "drivers/robosense/byte_order.h"

namespace wsdf::robosense {
namespace {

constexpr std::array<std::uint8_t, 8> kDifopId = {0xA5, 0xFF, 0x00, 0x5A, 0x11, 0x11, 0x55, 0x55};

// RS-16 offsets (PROTOCOLS.md §1.8).
constexpr std::size_t kRpmOffset = 8;
constexpr std::size_t kLidarIpOffset = 10;
constexpr std::size_t kHostIpOffset = 14;
constexpr std::size_t kMacOffset = 18;
constexpr std::size_t kFovOffset = 32;
constexpr std::size_t kTopFirmwareOffset = 40;
constexpr std::size_t kBottomFirmwareOffset = 45;
constexpr std::size_t kRs16SerialOffset = 292;
constexpr std::size_t kReturnModeOffset = 300;
constexpr std::size_t kRs16CurrentRpmOffset = 373;
constexpr std::size_t kRs16VerticalOffset = 1165;
// Helios-16P offsets (§1.15).
constexpr std::size_t kHeliosMsopPortOffset = 24;
constexpr std::size_t kHeliosDifopPortOffset = 28;
constexpr std::size_t kHeliosSerialOffset = 292;
constexpr std::size_t kHeliosRealRpmOffset = 342 + 10;
constexpr std::size_t kHeliosVerticalOffset = 468;
constexpr std::size_t kHeliosHorizontalOffset = 564;

template <std::size_t N>
std::array<std::uint8_t, N> CopyBytes(std::span<const std::uint8_t> bytes, std::size_t offset) {
  std::array<std::uint8_t, N> out{};
  std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(offset), N, out.begin());
  return out;
}

void DecodeCommon(std::span<const std::uint8_t> bytes, RoboSenseDeviceInfo* info) {
  info->motor_rpm = ReadU16Be(bytes, kRpmOffset);
  info->lidar_ip = CopyBytes<4>(bytes, kLidarIpOffset);
  info->host_ip = CopyBytes<4>(bytes, kHostIpOffset);
  info->mac = CopyBytes<6>(bytes, kMacOffset);
  info->fov_start_cdeg = ReadU16Be(bytes, kFovOffset);
  info->fov_end_cdeg = ReadU16Be(bytes, kFovOffset + 2);
  info->top_firmware = CopyBytes<5>(bytes, kTopFirmwareOffset);
  info->bottom_firmware = CopyBytes<5>(bytes, kBottomFirmwareOffset);
  info->return_mode_byte = bytes[kReturnModeOffset];
}

std::optional<ReturnMode> Rs16ReturnMode(std::uint8_t byte) {
  switch (byte) {
    case 0x00:
      return ReturnMode::kDual;
    case 0x01:
      return ReturnMode::kStrongest;
    case 0x02:
      return ReturnMode::kLast;
    default:
      return std::nullopt;
  }
}

std::optional<ReturnMode> HeliosReturnMode(std::uint8_t byte) {
  switch (byte) {
    case 0x00:
      return ReturnMode::kDual;
    case 0x04:
      return ReturnMode::kStrongest;
    case 0x05:
      return ReturnMode::kLast;
    case 0x06:
      return ReturnMode::kNearest;
    default:
      return std::nullopt;
  }
}

bool IsUnflashed(std::uint8_t byte) { return byte == 0x00 || byte == 0xFF; }

std::optional<RoboSenseCalibration> Rs16Calibration(std::span<const std::uint8_t> bytes,
                                                    RoboSenseModel model) {
  const bool unflashed =
      std::all_of(bytes.begin() + kRs16VerticalOffset, bytes.begin() + kRs16VerticalOffset + 4, IsUnflashed);
  if (unflashed) return std::nullopt;
  RoboSenseCalibration calibration = RoboSenseCalibration::Defaults(model);
  for (std::size_t i = 0; i < kLaserCount; ++i) {
    const double magnitude_deg = static_cast<double>(ReadU24Be(bytes, kRs16VerticalOffset + 3 * i)) * 1e-4;
    calibration.vertical_deg[i] = i < 8 ? -magnitude_deg : magnitude_deg;
    calibration.horizontal_cdeg[i] = 0;  // The RS-16 has no horizontal correction (§1.6).
  }
  if (!calibration.Validate().empty()) return std::nullopt;
  return calibration;
}

std::optional<std::int32_t> HeliosAngleCdeg(std::span<const std::uint8_t> bytes, std::size_t offset) {
  const std::uint8_t sign = bytes[offset];
  if (sign > 1) return std::nullopt;  // 0xFF = not flashed.
  const std::int32_t magnitude = ReadU16Be(bytes, offset + 1);
  return sign == 0 ? magnitude : -magnitude;
}

std::optional<RoboSenseCalibration> HeliosCalibration(std::span<const std::uint8_t> bytes) {
  RoboSenseCalibration calibration;
  for (std::size_t i = 0; i < kLaserCount; ++i) {
    const auto vertical = HeliosAngleCdeg(bytes, kHeliosVerticalOffset + 3 * i);
    const auto horizontal = HeliosAngleCdeg(bytes, kHeliosHorizontalOffset + 3 * i);
    if (!vertical || !horizontal) return std::nullopt;
    calibration.vertical_deg[i] = static_cast<double>(*vertical) * 0.01;
    calibration.horizontal_cdeg[i] = *horizontal;
  }
  if (!calibration.Validate().empty()) return std::nullopt;
  return calibration;
}

}  // namespace

std::string_view DifopErrorName(DifopError error) {
  switch (error) {
    case DifopError::kNone:
      return "ok";
    case DifopError::kWrongLength:
      return "wrong length";
    case DifopError::kWrongHeader:
      return "wrong header";
    case DifopError::kUnknownReturnMode:
      return "unknown return mode";
  }
  return "unknown";
}

double Rs16DistanceUnitFromFirmware(std::uint8_t b41, std::uint8_t b42, std::uint8_t b43) {
  const auto is = [&](std::uint8_t a, std::uint8_t b, std::uint8_t c) {
    return b41 == a && b42 == b && b43 == c;
  };
  const bool old_firmware =
      is(0x00, 0x00, 0x00) || is(0xFF, 0xFF, 0xFF) || is(0x55, 0xAA, 0x5A) || is(0xE9, 0x01, 0x00);
  return old_firmware ? 0.01 : 0.005;
}

DifopError RoboSenseDifopDecoder::Decode(std::span<const std::uint8_t> bytes,
                                         RoboSenseDeviceInfo* info) const {
  if (bytes.size() != kPacketBytes) return DifopError::kWrongLength;
  if (!std::equal(kDifopId.begin(), kDifopId.end(), bytes.begin())) return DifopError::kWrongHeader;
  *info = RoboSenseDeviceInfo{};
  info->model = model_;
  DecodeCommon(bytes, info);
  if (model_ == RoboSenseModel::kRs16) {
    DecodeRs16(bytes, info);
  } else {
    DecodeHelios(bytes, info);
  }
  const auto mode = model_ == RoboSenseModel::kRs16 ? Rs16ReturnMode(info->return_mode_byte)
                                                    : HeliosReturnMode(info->return_mode_byte);
  if (!mode) return DifopError::kUnknownReturnMode;
  info->return_mode = *mode;
  return DifopError::kNone;
}

void RoboSenseDifopDecoder::DecodeRs16(std::span<const std::uint8_t> bytes, RoboSenseDeviceInfo* info) const {
  info->msop_port = ReadU16Be(bytes, 24);
  info->difop_port = ReadU16Be(bytes, 26);
  info->serial_number = CopyBytes<6>(bytes, kRs16SerialOffset);
  info->measured_rpm = ReadU16Be(bytes, kRs16CurrentRpmOffset);
  info->distance_unit_m = Rs16DistanceUnitFromFirmware(bytes[41], bytes[42], bytes[43]);
  info->calibration = Rs16Calibration(bytes, model_);
}

void RoboSenseDifopDecoder::DecodeHelios(std::span<const std::uint8_t> bytes,
                                         RoboSenseDeviceInfo* info) const {
  info->msop_port = ReadU16Be(bytes, kHeliosMsopPortOffset);
  info->difop_port = ReadU16Be(bytes, kHeliosDifopPortOffset);
  info->serial_number = CopyBytes<6>(bytes, kHeliosSerialOffset);
  info->measured_rpm = ReadU16Be(bytes, kHeliosRealRpmOffset);
  info->distance_unit_m = ModelConstants(model_).distance_unit_m;
  info->calibration = HeliosCalibration(bytes);
}

}  // namespace wsdf::robosense
