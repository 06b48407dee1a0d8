#pragma once

#include <array>
#include <cstdint>

#include "core/common/sensor_time.h"
#include "drivers/robosense/robosense_calibration.h"
#include "drivers/robosense/robosense_device_info.h"
#include "drivers/robosense/robosense_model.h"

namespace wsdf::robosense {

/// One block of an MSOP packet to encode: azimuth and 32 raw (distance, intensity) records.
struct MsopBlockContents {
  std::uint16_t azimuth_cdeg = 0;                              ///< 0..35999, 0.01°.
  std::array<std::uint16_t, kRecordsPerBlock> distance_raw{};  ///< Distance LSBs; 0 = no return.
  std::array<std::uint8_t, kRecordsPerBlock> intensity{};
};

/// The contents of one MSOP packet to encode.
struct MsopPacketContents {
  SensorTime stamp{};           ///< Time of the first firing (RS-16: written as UTC YMD).
  float temperature_c = 25.0f;  ///< Written with 0.0625 °C resolution.
  std::array<MsopBlockContents, kBlocksPerPacket> blocks{};
};

/// The DIFOP fields this project reads, to encode.
struct DifopContents {
  std::uint16_t motor_rpm = 600;
  ReturnMode return_mode = ReturnMode::kStrongest;
  RoboSenseCalibration calibration;  ///< RS-16: lasers 0–7 are written as downward (sign implicit).
  std::array<std::uint8_t, 4> lidar_ip{192, 168, 1, 200};
  std::array<std::uint8_t, 4> host_ip{192, 168, 1, 102};
  std::array<std::uint8_t, 6> mac{};
  std::uint16_t msop_port = 6699;
  std::uint16_t difop_port = 7788;
  std::uint16_t fov_start_cdeg = 0;
  std::uint16_t fov_end_cdeg = 36000;
  std::array<std::uint8_t, 5> top_firmware{0x07, 0x14, 0x04, 0x01, 0xF0};  ///< Newer firmware: 0.5 cm.
  std::array<std::uint8_t, 5> bottom_firmware{0x08, 0x02, 0x09, 0x00, 0x00};
  std::array<std::uint8_t, 6> serial_number{};
};

/// Writes MSOP and DIFOP packets by the layouts of PROTOCOLS.md §1.2, §1.8–1.9 (RS-16) and §1.15
/// (Helios-16P): the inverse of the decoders, for round-trip tests and for synthesising recordings.
/// Reserved bytes are zero. Pure and stateless; thread-safe.
class RoboSensePacketEncoder {
 public:
  using Packet = std::array<std::uint8_t, kPacketBytes>;

  explicit RoboSensePacketEncoder(RoboSenseModel model) : model_(model) {}

  Packet EncodeMsop(const MsopPacketContents& contents) const;
  Packet EncodeDifop(const DifopContents& contents) const;

  /// Distance in metres to LSBs of `unit_m`, rounded; negative, NaN or 0 → 0 (no return);
  /// saturates at 65535.
  static std::uint16_t DistanceToRaw(double distance_m, double unit_m);

 private:
  void WriteTimestamp(SensorTime stamp, Packet* packet) const;
  void WriteDifopAngles(const RoboSenseCalibration& calibration, Packet* packet) const;

  RoboSenseModel model_;
};

}  // namespace wsdf::robosense
