#pragma once
// MemoryFile: fuzz input as a file that the code under test opens by path (libpcap, the CARMEN reader,
// yaml-cpp's LoadFile), without touching the disk: a memfd, reused across inputs, named
// /proc/self/fd/N.

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace wsdf::fuzz {

class MemoryFile {
 public:
  MemoryFile() : fd_(::memfd_create("wsdf-fuzz-input", MFD_CLOEXEC)) {
    if (fd_ < 0) std::abort();  // the fuzzer cannot run at all
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  ~MemoryFile() { ::close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  /// Replaces the contents with `size` bytes; returns the path that opens them.
  const std::string& Set(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0) std::abort();
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      if (n <= 0) std::abort();
      done += static_cast<std::size_t>(n);
    }
    return path_;
  }

 private:
  int fd_;
  std::string path_;
};

}  // namespace wsdf::fuzz
