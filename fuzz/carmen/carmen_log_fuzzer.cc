// Fuzzes a whole CARMEN log through the reader (ReadCarmenLog: plain or gzip, every odometry mode, ODOM
// accumulation, stamp checks): any bytes give a log or a CarmenLogError, never a crash, and every scan
// that is read is consistent. Byte 0 selects the odometry mode.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "drivers/carmen/carmen_log_error.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "fuzz/memory_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static wsdf::fuzz::MemoryFile file;
  if (size == 0) return 0;
  wsdf::carmen::CarmenReaderOptions options;
  constexpr wsdf::carmen::CarmenOdometryMode kModes[] = {
      wsdf::carmen::CarmenOdometryMode::kAuto, wsdf::carmen::CarmenOdometryMode::kLaser,
      wsdf::carmen::CarmenOdometryMode::kOdom, wsdf::carmen::CarmenOdometryMode::kNone};
  options.odometry = kModes[data[0] % 4];
  try {
    const wsdf::carmen::CarmenLog log = wsdf::carmen::ReadCarmenLog(file.Set(data + 1, size - 1), options);
    if (log.scans.size() > log.lines) std::abort();
    for (const wsdf::carmen::CarmenScan& scan : log.scans) {
      if (!std::isfinite(scan.ipc_timestamp_s) || !std::isfinite(scan.logged_pose.x())) std::abort();
    }
  } catch (const wsdf::carmen::CarmenLogError&) {
  }
  return 0;
}
