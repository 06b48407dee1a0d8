#include "daemon/files/text_file_error.h"

namespace wsdf {
namespace {

std::string Format(const std::string& file, std::size_t line, const std::string& what) {
  return line == 0 ? file + ": " + what : file + ":" + std::to_string(line) + ": " + what;
}

}  // namespace

TextFileError::TextFileError(const std::string& file, std::size_t line, const std::string& what)
    : std::runtime_error(Format(file, line, what)), line_(line) {}

}  // namespace wsdf
