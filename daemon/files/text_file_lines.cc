#include "daemon/files/text_file_lines.h"

#include <cassert>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "drivers/carmen/text_tokens.h"

namespace wsdf {

std::string ReadTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw TextFileError(path.string(), 0, "cannot open: not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TextFileError(path.string(), 0, "cannot open");
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw TextFileError(path.string(), 0, "read error");
  return std::move(contents).str();
}

bool ParseNumberFields(std::string_view line, std::span<const char* const> field_names,
                       std::span<double> values, std::string* error) {
  assert(field_names.size() == values.size());
  error->clear();
  const std::vector<std::string_view> tokens = SplitTokens(line);
  if (tokens.empty() || tokens.front().front() == '#') return false;
  if (tokens.size() != field_names.size()) {
    std::string names;
    for (const char* name : field_names) {  // appended: `"x" + std::string` trips GCC 12's -O3 -Wrestrict
      if (!names.empty()) names += ' ';
      names += name;
    }
    *error = "expected " + std::to_string(field_names.size()) + " values (" + names + "), got " +
             std::to_string(tokens.size());
    return false;
  }
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::optional<double> value = ParseDouble(tokens[i]);
    if (!value || !std::isfinite(*value)) {
      *error = std::string(field_names[i]) + " \"" + std::string(tokens[i]) + "\" is not a finite number";
      return false;
    }
    values[i] = *value;
  }
  return true;
}

}  // namespace wsdf
