#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace wsdf {

/// Reads a text file line by line, transparently decompressing it when it is gzip-compressed (detected
/// by the magic bytes 1f 8b; zlib's gzread does the decompression, and reads a plain file as it is).
/// Lines are returned without their '\n' (a '\r' before it is kept; callers that split on whitespace do
/// not care). Not thread-safe; owns its zlib handle (move-only).
class GzipLineReader {
 public:
  enum class Status { kLine, kEndOfFile, kError };

  /// Opens `path`. On failure, ReadLine() returns kError and error() says why.
  explicit GzipLineReader(const std::filesystem::path& path, std::size_t max_line_bytes = 16u << 20);
  ~GzipLineReader();
  GzipLineReader(const GzipLineReader&) = delete;
  GzipLineReader& operator=(const GzipLineReader&) = delete;

  /// Reads the next line into `*line`. kError on a read or decompression error (a truncated gzip stream,
  /// say) or a line longer than `max_line_bytes`; error() then says what failed.
  Status ReadLine(std::string* line);

  bool is_open() const { return file_ != nullptr; }
  bool gzip_compressed() const { return gzip_compressed_; }
  const std::string& error() const { return error_; }

 private:
  Status Fail(std::string what);

  void* file_ = nullptr;  // gzFile; kept opaque so that users need not include zlib.h.
  std::size_t max_line_bytes_;
  bool gzip_compressed_ = false;
  bool at_end_ = false;
  std::string error_;
};

}  // namespace wsdf
