#include "daemon/files/text_file_lines.h"

#include <fstream>
#include <sstream>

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

}  // namespace wsdf
