#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "daemon/files/text_file_error.h"

namespace wsdf {

/// Reads a whole file into a string. Throws TextFileError (line 0) if it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path);

/// Parses a line of exactly `field_names.size()` whitespace-separated finite numbers into `values` (same
/// size). Returns false with `*error` empty for a blank or `#` line, and false with `*error` saying what is
/// wrong for a malformed one ("expected 8 values (t1 t2 ...), got 7", "x \"abc\" is not a finite number").
bool ParseNumberFields(std::string_view line, std::span<const char* const> field_names,
                       std::span<double> values, std::string* error);

/// Parses `contents` line by line with `parse_line(std::string_view line, std::string* error) ->
/// std::optional<T>` (nullopt with an empty error = skip the line, nullopt with an error = malformed) and
/// calls `consume(T)` for every parsed value. Throws TextFileError(`source_name`, line, error) on the
/// first malformed line.
template <typename ParseLine, typename Consume>
void ParseTextLines(std::string_view contents, const std::string& source_name, ParseLine parse_line,
                    Consume consume) {
  std::size_t line_number = 0;
  while (!contents.empty()) {
    const std::size_t end = contents.find('\n');
    const std::string_view line = contents.substr(0, end);
    contents.remove_prefix(end == std::string_view::npos ? contents.size() : end + 1);
    ++line_number;
    std::string error;
    auto value = parse_line(line, &error);
    if (value) {
      consume(std::move(*value));
    } else if (!error.empty()) {
      throw TextFileError(source_name, line_number, error);
    }
  }
}

}  // namespace wsdf
