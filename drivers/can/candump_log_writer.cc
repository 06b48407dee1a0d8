#include "drivers/can/candump_log_writer.h"

#include <optional>

namespace wsdf::can {

bool CandumpLogWriter::Write(const CandumpRecord& record) {
  const std::optional<std::string> line = FormatCandumpLine(record);
  if (!line || !*output_) {
    ++stats_.rejected;
    return false;
  }
  *output_ << *line << '\n';
  ++stats_.written;
  return static_cast<bool>(*output_);
}

}  // namespace wsdf::can
