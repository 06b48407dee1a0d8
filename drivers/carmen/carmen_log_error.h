#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace wsdf::carmen {

/// A CARMEN log that cannot be read or has a malformed line. what() is `file:line: what is wrong`, or
/// `file: what is wrong` when no single line is at fault (the file cannot be opened, say).
/// Value type; thread-compatible.
class CarmenLogError : public std::runtime_error {
 public:
  CarmenLogError(const std::string& file, std::size_t line, const std::string& what);
  /// 1-based number of the offending line; 0 if the error is not about one line.
  std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

}  // namespace wsdf::carmen
