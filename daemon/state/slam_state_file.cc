#include "daemon/state/slam_state_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "daemon/atomic_file_writer.h"
#include "daemon/state/slam_state_codec.h"

namespace wsdf {
namespace {

/// fsync of the directory holding `path`, so that the rename that replaced it survives a power cut.
bool SyncParentDirectory(const std::filesystem::path& path, std::string* error) {
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : ".";
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    *error = "cannot sync the directory " + directory.string() + ": " + std::strerror(errno);
    if (fd >= 0) ::close(fd);
    return false;
  }
  ::close(fd);
  return true;
}

}  // namespace

bool SaveSlamStateFile(const std::filesystem::path& path, const SlamState& state, std::string* error) {
  return WriteFileAtomically(path, EncodeSlamState(state), error) && SyncParentDirectory(path, error);
}

bool LoadSlamStateFile(const std::filesystem::path& path, const FrontEndOptions& base, SlamState* state,
                       std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path.string() + ": cannot open: " + std::strerror(errno);
    return false;
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) {
    *error = path.string() + ": cannot read";
    return false;
  }
  std::string decode_error;
  if (!DecodeSlamState(bytes.view(), base, state, &decode_error)) {
    *error = path.string() + ": " + decode_error;
    return false;
  }
  return true;
}

}  // namespace wsdf
