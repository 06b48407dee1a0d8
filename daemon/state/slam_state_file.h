#pragma once

#include <filesystem>
#include <string>

#include "core/front_end/front_end.h"
#include "core/slam/slam_state.h"

namespace wsdf {

/// Writes a state file (EncodeSlamState) atomically: a temporary file in the same directory, fsync, rename
/// over `path`, fsync of the directory. A crash at any moment leaves either the old file or the new one.
/// False with `*error` on failure (then `path` is as it was).
bool SaveSlamStateFile(const std::filesystem::path& path, const SlamState& state, std::string* error);

/// Reads and decodes a state file (DecodeSlamState with `base` as the configured front-end). On failure
/// returns false, leaves `*state` untouched and says in `*error` which file and what is wrong (cannot be
/// read, truncated, not a state file, unsupported version, checksum mismatch, malformed, invalid).
bool LoadSlamStateFile(const std::filesystem::path& path, const FrontEndOptions& base, SlamState* state,
                       std::string* error);

}  // namespace wsdf
