#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "drivers/can/candump_line.h"

namespace wsdf::can {

/// Counters of CandumpLogWriter.
struct CandumpLogWriterStats {
  std::uint64_t written = 0;   ///< Lines written.
  std::uint64_t rejected = 0;  ///< Records that cannot be logged (negative stamp, bad interface name).
};

/// Writes records as can-utils `candump -L` / `-l` lines, `(%010lu.%06lu) <iface> <frame>\n`, which
/// `canplayer -I` replays. Interface names are not padded (candump right-aligns them to the longest of the
/// interfaces on its command line; with one interface there is no padding). CAN FD flags are written
/// without CANFD_FDF. The caller owns the stream and checks it for I/O errors. Not thread-safe.
class CandumpLogWriter {
 public:
  /// `output` must outlive the writer.
  explicit CandumpLogWriter(std::ostream& output) : output_(&output) {}

  /// Writes one line; false (counted) when the record cannot be formatted or the stream has failed.
  bool Write(const CandumpRecord& record);

  const CandumpLogWriterStats& stats() const { return stats_; }

 private:
  std::ostream* output_;
  CandumpLogWriterStats stats_;
};

}  // namespace wsdf::can
