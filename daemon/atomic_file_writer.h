#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace wsdf {

/// Writes `contents` to `path` so that a reader never sees a half-written file: the bytes go to a temporary
/// file in the same directory, are flushed to disk (fsync), and the temporary is renamed over `path`.
/// On failure the temporary is removed, `path` is left as it was, and `*error` says what failed.
/// Thread-safe for distinct paths.
bool WriteFileAtomically(const std::filesystem::path& path, std::string_view contents, std::string* error);

/// Writes all of `contents` to the open file descriptor `fd`, retrying short writes and EINTR; false on an
/// error (errno says which).
bool WriteAllToFd(int fd, std::string_view contents);

}  // namespace wsdf
