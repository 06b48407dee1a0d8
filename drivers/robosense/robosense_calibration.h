#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "drivers/robosense/robosense_model.h"

namespace wsdf::robosense {

/// Angular calibration of the 16 lasers: where each laser points relative to the block azimuth.
/// Laser index = record index mod 16 (the sensor's internal order, not the ring). Value type.
///
/// Frames: sensor frame of PROTOCOLS.md §1.7 (x toward azimuth 0, y left, z up); the azimuth grows
/// clockwise seen from above. Vertical angles in degrees (positive up), azimuth offsets in 0.01°.
struct RoboSenseCalibration {
  /// Elevation of each laser, degrees.
  std::array<double, kLaserCount> vertical_deg{};
  /// Azimuth offset added to the interpolated block azimuth of each laser, 0.01 degree.
  std::array<std::int32_t, kLaserCount> horizontal_cdeg{};

  /// The nominal calibration of `model` (used until a DIFOP or angle file is available).
  static RoboSenseCalibration Defaults(RoboSenseModel model);

  /// Ring of each laser: the number of lasers with a smaller vertical angle (0 = lowest), as
  /// rs_driver's genUserChan.
  std::array<std::uint16_t, kLaserCount> Rings() const;

  /// Empty if every angle is finite and within ±90° (vertical) / ±90° (horizontal offset).
  std::string Validate() const;
};

}  // namespace wsdf::robosense
