// Fuzzes the candump log line parser. Invariant: whatever parses formats to a line that parses back to
// the same frame (up to the µs resolution of the log format).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/can/candump_line.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  std::string error;
  const std::optional<wsdf::can::CandumpRecord> record = wsdf::can::ParseCandumpLine(line, &error);
  if (!record) return 0;
  const std::optional<std::string> formatted = wsdf::can::FormatCandumpLine(*record);
  if (!formatted) return 0;  // E.g. an interface name with a tab: parseable, not loggable.
  const std::optional<wsdf::can::CandumpRecord> again = wsdf::can::ParseCandumpLine(*formatted, &error);
  if (!again || again->frame.id != record->frame.id || again->frame.length != record->frame.length ||
      again->frame.data != record->frame.data || again->frame.extended != record->frame.extended ||
      again->frame.fd != record->frame.fd || again->frame.remote != record->frame.remote) {
    __builtin_trap();
  }
  return 0;
}
