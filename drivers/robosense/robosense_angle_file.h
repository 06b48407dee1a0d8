#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "drivers/robosense/robosense_calibration.h"

namespace wsdf::robosense {

/// Result of reading an angle file: a calibration, or an error message.
struct AngleFileResult {
  std::optional<RoboSenseCalibration> calibration;
  std::string error;  ///< Empty on success.
};

/// Parses a plain-text angle file in the style of rs_driver's angle.csv: one line per laser in the
/// sensor's internal order, `vertical_deg[,horizontal_deg]` (degrees; blank lines ignored; surrounding
/// spaces, tabs and CR allowed). Exactly 16 lines. Horizontal offsets are rounded to the nearest 0.01°.
/// Pure; never throws.
AngleFileResult ParseAngleFile(std::string_view text);

/// Reads `path` and parses it with ParseAngleFile(). I/O; never throws.
AngleFileResult LoadAngleFile(const std::string& path);

}  // namespace wsdf::robosense
