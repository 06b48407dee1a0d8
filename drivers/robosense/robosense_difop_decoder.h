#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "drivers/robosense/robosense_device_info.h"
#include "drivers/robosense/robosense_model.h"

namespace wsdf::robosense {

/// Why a DIFOP was rejected.
enum class DifopError { kNone, kWrongLength, kWrongHeader, kUnknownReturnMode };

std::string_view DifopErrorName(DifopError error);

/// Decodes DIFOP (device information) packets of one model: bytes -> RoboSenseDeviceInfo.
/// Pure: no I/O, no state; thread-safe. Layouts: PROTOCOLS.md §1.8–1.9 (RS-16) and §1.15 (Helios-16P).
///
/// Calibration: RS-16 angles are 24-bit BE in 0.0001° (lasers 0–7 negative); Helios-16P entries
/// are a sign byte plus u16 BE in 0.01°. The calibration is left empty, not rejected, when the region
/// is unflashed (RS-16: 00/FF) or out of range, so the caller keeps its previous angles.
class RoboSenseDifopDecoder {
 public:
  explicit RoboSenseDifopDecoder(RoboSenseModel model) : model_(model) {}

  /// Decodes `bytes` into `*info`; on error `*info` is unspecified.
  DifopError Decode(std::span<const std::uint8_t> bytes, RoboSenseDeviceInfo* info) const;

 private:
  void DecodeRs16(std::span<const std::uint8_t> bytes, RoboSenseDeviceInfo* info) const;
  void DecodeHelios(std::span<const std::uint8_t> bytes, RoboSenseDeviceInfo* info) const;

  RoboSenseModel model_;
};

/// RS-16 distance unit from the top-board firmware bytes 41..43 (legacy ros_rslidar rule, §1.2):
/// 00 00 00, FF FF FF, 55 AA 5A or E9 01 00 mean 1 cm, anything else 0.5 cm.
double Rs16DistanceUnitFromFirmware(std::uint8_t b41, std::uint8_t b42, std::uint8_t b43);

}  // namespace wsdf::robosense
