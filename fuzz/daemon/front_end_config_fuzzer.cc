// Fuzzes the strict front-end configuration loader (LoadFrontEndOptionsFile, as `--config` reads it):
// any bytes give options or errors, never a crash or an exception, and options that load are valid.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "daemon/front_end_config.h"
#include "fuzz/memory_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static wsdf::fuzz::MemoryFile file;
  wsdf::FrontEndOptions options;
  const std::vector<std::string> errors =
      wsdf::LoadFrontEndOptionsFile(file.Set(data, size), {"can", "lidar", "daemon"}, &options);
  if (errors.empty() && !options.Validate().empty()) std::abort();
  return 0;
}
