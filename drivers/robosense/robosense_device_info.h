#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "drivers/robosense/robosense_calibration.h"
#include "drivers/robosense/robosense_model.h"

namespace wsdf::robosense {

/// Return mode announced by the DIFOP (RS-16 byte 300: 00/01/02; Helios-16P: 00/04/05/06).
enum class ReturnMode : std::uint8_t { kDual, kStrongest, kLast, kNearest };

/// Everything a DIFOP tells about the device. Value type.
struct RoboSenseDeviceInfo {
  RoboSenseModel model = RoboSenseModel::kRs16;
  std::uint16_t motor_rpm = 0;     ///< Configured motor speed (MOT_SPD), rev/min.
  std::uint16_t measured_rpm = 0;  ///< Measured speed from the diagnostics block, rev/min.
  std::array<std::uint8_t, 4> lidar_ip{};
  std::array<std::uint8_t, 4> host_ip{};
  std::array<std::uint8_t, 6> mac{};
  std::uint16_t msop_port = 0;
  std::uint16_t difop_port = 0;
  std::uint16_t fov_start_cdeg = 0;  ///< FOV start azimuth, 0.01°.
  std::uint16_t fov_end_cdeg = 0;    ///< FOV end azimuth, 0.01°.
  std::array<std::uint8_t, 5> top_firmware{};
  std::array<std::uint8_t, 5> bottom_firmware{};
  std::array<std::uint8_t, 6> serial_number{};
  std::uint8_t return_mode_byte = 0;  ///< Raw byte 300.
  ReturnMode return_mode = ReturnMode::kStrongest;
  double distance_unit_m = 0.0;  ///< Metres per MSOP distance LSB implied by the firmware.
  /// Angles from the DIFOP; nullopt when the region is not flashed or holds impossible values.
  std::optional<RoboSenseCalibration> calibration;
};

}  // namespace wsdf::robosense
