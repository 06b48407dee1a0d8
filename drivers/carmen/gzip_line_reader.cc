#include "drivers/carmen/gzip_line_reader.h"

#include <array>
#include <cstring>
#include <fstream>
#include <utility>

#include <zlib.h>

namespace wsdf {
namespace {

constexpr unsigned kZlibBufferBytes = 256u * 1024u;
constexpr int kChunkBytes = 64 * 1024;

bool HasGzipMagic(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 2> magic{};
  if (!in.read(magic.data(), magic.size())) return false;
  return static_cast<unsigned char>(magic[0]) == 0x1f && static_cast<unsigned char>(magic[1]) == 0x8b;
}

gzFile AsGz(void* file) { return static_cast<gzFile>(file); }

}  // namespace

GzipLineReader::GzipLineReader(const std::filesystem::path& path, std::size_t max_line_bytes)
    : max_line_bytes_(max_line_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    error_ = "cannot open: not a regular file";
    return;
  }
  gzip_compressed_ = HasGzipMagic(path);
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) {
    error_ = std::string("cannot open: ") + std::strerror(errno);
    return;
  }
  gzbuffer(file, kZlibBufferBytes);
  file_ = file;
}

GzipLineReader::~GzipLineReader() {
  if (file_ != nullptr) gzclose(AsGz(file_));
}

GzipLineReader::Status GzipLineReader::Fail(std::string what) {
  error_ = std::move(what);
  return Status::kError;
}

GzipLineReader::Status GzipLineReader::ReadLine(std::string* line) {
  if (file_ == nullptr) return Status::kError;
  if (at_end_) return Status::kEndOfFile;
  line->clear();
  std::array<char, kChunkBytes> chunk{};
  while (true) {
    if (gzgets(AsGz(file_), chunk.data(), kChunkBytes) == nullptr) {
      int code = Z_OK;
      const char* message = gzerror(AsGz(file_), &code);
      if (code != Z_OK && code != Z_STREAM_END) return Fail(std::string("read error: ") + message);
      at_end_ = true;
      return line->empty() ? Status::kEndOfFile : Status::kLine;
    }
    const std::size_t length = std::strlen(chunk.data());
    const bool complete = length > 0 && chunk[length - 1] == '\n';
    line->append(chunk.data(), complete ? length - 1 : length);
    if (line->size() > max_line_bytes_) {
      return Fail("line longer than " + std::to_string(max_line_bytes_) + " bytes");
    }
    if (complete) return Status::kLine;
  }
}

}  // namespace wsdf
