#pragma once

#include <cstddef>
#include <cstdio>

namespace wsdf {

/// A one-line progress bar on a terminal: drawn only when the stream is a TTY, redrawn at most every
/// percent. Not thread-safe.
class ProgressBar {
 public:
  ProgressBar(std::FILE* stream, std::size_t total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void Update(std::size_t done);

 private:
  std::FILE* stream_;
  std::size_t total_;
  bool enabled_;
  int last_percent_ = -1;
};

}  // namespace wsdf
