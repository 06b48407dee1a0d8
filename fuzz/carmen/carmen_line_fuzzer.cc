// Fuzzes ParseCarmenLine: any bytes must give a record, a skipped line or a ParseError, never a crash,
// and a laser record must be internally consistent.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "drivers/carmen/carmen_log_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  const wsdf::carmen::CarmenLine parsed = wsdf::carmen::ParseCarmenLine(line);
  if (const auto* laser = std::get_if<wsdf::carmen::CarmenLaserRecord>(&parsed)) {
    if (laser->scan.ranges_m.empty() && laser->type == wsdf::carmen::CarmenLaserRecord::Type::kFlaser)
      std::abort();
    if (laser->scan.ranges_m.size() > 10000) std::abort();
    if (!std::isfinite(laser->ipc_timestamp_s) || !std::isfinite(laser->laser_pose.x())) std::abort();
  } else if (const auto* error = std::get_if<wsdf::carmen::CarmenParseError>(&parsed)) {
    if (error->message.empty()) std::abort();
  }
  return 0;
}
