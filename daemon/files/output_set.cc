#include "daemon/files/output_set.h"

#include "daemon/atomic_file_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace wsdf {
namespace {

std::string ErrnoMessage(const std::string& what, const std::filesystem::path& path, int error_number) {
  return what + " " + path.string() + ": " + std::strerror(error_number);
}

// Flushes a file written by someone else (Stage() or a writer that opened StagingPath()) to disk.
bool SyncFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

}  // namespace

OutputSet::~OutputSet() { Abort(); }

const OutputSet::Output* OutputSet::Find(const std::filesystem::path& path) const {
  for (const Output& output : outputs_) {
    if (output.path == path) return &output;
  }
  return nullptr;
}

bool OutputSet::Add(const std::filesystem::path& path, std::string* error) {
  if (Find(path) != nullptr) {
    *error = "output " + path.string() + " is given twice";
    return false;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    *error = "cannot write " + path.string() + ": it is a directory";
    return false;
  }
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : ".";
  // Appended, not `"." + name`: GCC 12 at -O3 reports a false -Wrestrict in operator+(const char*, string).
  std::string temporary_name(".");
  temporary_name.append(path.filename().string()).append(".tmpXXXXXX");
  const std::string pattern = (directory / temporary_name).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    *error = ErrnoMessage("cannot create", path, errno);
    return false;
  }
  const bool chmod_ok = ::fchmod(fd, 0644) == 0;
  const int chmod_errno = errno;
  ::close(fd);
  Output output{path, std::filesystem::path(name.data()), std::filesystem::exists(path, ec)};
  if (!chmod_ok) {
    ::unlink(output.temporary.c_str());
    *error = ErrnoMessage("cannot set permissions of", output.temporary, chmod_errno);
    return false;
  }
  outputs_.push_back(std::move(output));
  return true;
}

bool OutputSet::Stage(const std::filesystem::path& path, std::string_view contents, std::string* error) {
  const Output* output = Find(path);
  if (output == nullptr) {
    *error = "output " + path.string() + " was not added";
    return false;
  }
  const int fd = ::open(output->temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) {
    *error = ErrnoMessage("cannot write", path, errno);
    return false;
  }
  bool ok = WriteAllToFd(fd, contents);
  int error_number = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    error_number = errno;
  }
  if (!ok) *error = ErrnoMessage("cannot write", path, error_number);
  return ok;
}

const std::filesystem::path& OutputSet::StagingPath(const std::filesystem::path& path) const {
  const Output* output = Find(path);
  if (output == nullptr) {  // a programmer error: every output is added before it is written
    std::fprintf(stderr, "OutputSet: %s was not added\n", path.c_str());
    std::abort();
  }
  return output->temporary;
}

bool OutputSet::Commit(std::string* error) {
  for (const Output& output : outputs_) {
    if (!SyncFile(output.temporary)) {
      *error = ErrnoMessage("cannot flush the temporary file of", output.path, errno);
      Abort();
      return false;
    }
  }
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (std::rename(outputs_[i].temporary.c_str(), outputs_[i].path.c_str()) == 0) continue;
    *error = ErrnoMessage("cannot rename the temporary file to", outputs_[i].path, errno);
    for (std::size_t j = 0; j < i; ++j) {
      if (!outputs_[j].existed) ::unlink(outputs_[j].path.c_str());
    }
    outputs_.erase(outputs_.begin(), outputs_.begin() + static_cast<std::ptrdiff_t>(i));
    Abort();
    return false;
  }
  outputs_.clear();
  return true;
}

void OutputSet::Abort() {
  for (const Output& output : outputs_) ::unlink(output.temporary.c_str());
  outputs_.clear();
}

}  // namespace wsdf
