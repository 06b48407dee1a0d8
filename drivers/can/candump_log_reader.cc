#include "drivers/can/candump_log_reader.h"

#include <cerrno>
#include <cstring>
#include <utility>

namespace wsdf::can {
namespace {

/// Longest accepted line: an FD frame line is under 200 characters; canplayer allows 6299 for CAN XL.
constexpr std::size_t kMaxLineLength = 8192;

}  // namespace

CandumpLogReader::CandumpLogReader(std::istream& input, std::string name)
    : input_(&input), name_(std::move(name)) {}

std::unique_ptr<CandumpLogReader> CandumpLogReader::Open(const std::filesystem::path& path,
                                                         std::string* error) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) {
    *error = path.string() + ": cannot open: " + std::strerror(errno);
    return nullptr;
  }
  auto reader = std::make_unique<CandumpLogReader>(*file, path.string());
  reader->file_ = std::move(file);
  return reader;
}

std::optional<CandumpRecord> CandumpLogReader::Next() {
  std::string line;
  while (std::getline(*input_, line)) {
    ++stats_.lines;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') {
      ++stats_.skipped;
      continue;
    }
    std::string what;
    std::optional<CandumpRecord> record;
    if (line.size() > kMaxLineLength) {
      what = "line longer than " + std::to_string(kMaxLineLength) + " characters";
    } else {
      record = ParseCandumpLine(line, &what);
    }
    if (record) {
      ++stats_.records;
      return record;
    }
    ++stats_.errors;
    last_error_ = name_ + ":" + std::to_string(stats_.lines) + ": " + what;
    if (first_error_.empty()) first_error_ = last_error_;
  }
  return std::nullopt;
}

}  // namespace wsdf::can
