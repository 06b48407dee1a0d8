// Fuzzes the RoboSense angle file parser (ParseAngleFile, the CSV given with --angles): any text gives
// angles or an error message, never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "drivers/robosense/robosense_angle_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const wsdf::robosense::AngleFileResult result = wsdf::robosense::ParseAngleFile(text);
  if (result.calibration.has_value() == !result.error.empty()) std::abort();  // exactly one of the two
  return 0;
}
