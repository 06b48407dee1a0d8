#include "drivers/robosense/robosense_calibration.h"

#include <cmath>

namespace wsdf::robosense {

RoboSenseCalibration RoboSenseCalibration::Defaults(RoboSenseModel model) {
  const RoboSenseModelConstants& constants = ModelConstants(model);
  RoboSenseCalibration calibration;
  calibration.vertical_deg = constants.default_vertical_deg;
  calibration.horizontal_cdeg = constants.default_horizontal_cdeg;
  return calibration;
}

std::array<std::uint16_t, kLaserCount> RoboSenseCalibration::Rings() const {
  std::array<std::uint16_t, kLaserCount> rings{};
  for (std::size_t i = 0; i < kLaserCount; ++i) {
    std::uint16_t lower = 0;
    for (std::size_t j = 0; j < kLaserCount; ++j) {
      if (vertical_deg[j] < vertical_deg[i]) ++lower;
    }
    rings[i] = lower;
  }
  return rings;
}

std::string RoboSenseCalibration::Validate() const {
  for (std::size_t i = 0; i < kLaserCount; ++i) {
    if (!std::isfinite(vertical_deg[i]) || std::abs(vertical_deg[i]) >= 90.0) {
      return "vertical angle of laser " + std::to_string(i) + " is not within (-90, 90) degrees";
    }
    if (horizontal_cdeg[i] <= -9000 || horizontal_cdeg[i] >= 9000) {
      return "horizontal offset of laser " + std::to_string(i) + " is not within (-90, 90) degrees";
    }
  }
  return {};
}

}  // namespace wsdf::robosense
