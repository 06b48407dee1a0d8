#include "daemon/atomic_file_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace wsdf {
namespace {

std::string ErrnoMessage(const std::string& what, const std::filesystem::path& path) {
  return what + " " + path.string() + ": " + std::strerror(errno);
}

}  // namespace

bool WriteAllToFd(int fd, std::string_view contents) {
  while (!contents.empty()) {
    const ssize_t written = ::write(fd, contents.data(), contents.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    contents.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

bool WriteFileAtomically(const std::filesystem::path& path, std::string_view contents, std::string* error) {
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : ".";
  // Appended, not `"." + name`: GCC 12 at -O3 reports a false -Wrestrict in operator+(const char*, string).
  std::string temporary_name(".");
  temporary_name.append(path.filename().string()).append(".tmpXXXXXX");
  std::string pattern = (directory / temporary_name).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    *error = ErrnoMessage("cannot create a temporary file for", path);
    return false;
  }
  const std::filesystem::path temporary(name.data());
  bool ok = WriteAllToFd(fd, contents);
  if (!ok) *error = ErrnoMessage("cannot write", temporary);
  if (ok && ::fchmod(fd, 0644) != 0) {
    ok = false;
    *error = ErrnoMessage("cannot set permissions of", temporary);
  }
  if (ok && ::fsync(fd) != 0) {
    ok = false;
    *error = ErrnoMessage("cannot flush", temporary);
  }
  if (::close(fd) != 0 && ok) {
    ok = false;
    *error = ErrnoMessage("cannot close", temporary);
  }
  if (ok && std::rename(temporary.c_str(), path.c_str()) != 0) {
    ok = false;
    *error = ErrnoMessage("cannot rename the temporary file to", path);
  }
  if (!ok) ::unlink(temporary.c_str());
  return ok;
}

}  // namespace wsdf
