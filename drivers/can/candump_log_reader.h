#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <string>

#include "drivers/can/candump_line.h"

namespace wsdf::can {

/// Counters of CandumpLogReader.
struct CandumpLogReaderStats {
  std::uint64_t lines = 0;    ///< Lines read.
  std::uint64_t records = 0;  ///< Frames returned.
  std::uint64_t skipped = 0;  ///< Blank lines and `#` comment lines.
  std::uint64_t errors = 0;   ///< Malformed lines, skipped (see last_error()).
};

/// Reads a can-utils candump log (`candump -l` / `-L` output) record by record, keeping the logged
/// timestamps. Blank and `#` lines are skipped; malformed lines are skipped, counted and reported as
/// `<name>:<line>: <what>` through last_error(). Not thread-safe.
class CandumpLogReader {
 public:
  /// Reads from `input`, naming it `name` in error messages. `input` must outlive the reader.
  CandumpLogReader(std::istream& input, std::string name);

  /// Opens a file; nullptr with `*error` set when it cannot be opened.
  static std::unique_ptr<CandumpLogReader> Open(const std::filesystem::path& path, std::string* error);

  /// The next well-formed record; nullopt at end of input.
  std::optional<CandumpRecord> Next();

  /// The most recent parse error, `<name>:<line>: <what>`; empty when there was none.
  const std::string& last_error() const { return last_error_; }
  /// The first parse error, in the same form; empty when there was none.
  const std::string& first_error() const { return first_error_; }
  const CandumpLogReaderStats& stats() const { return stats_; }

 private:
  std::unique_ptr<std::ifstream> file_;  ///< Owned stream when opened from a path.
  std::istream* input_;
  std::string name_;
  std::string last_error_;
  std::string first_error_;
  CandumpLogReaderStats stats_;
};

}  // namespace wsdf::can
