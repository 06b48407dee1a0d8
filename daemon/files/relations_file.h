#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/evaluation/relation.h"

namespace wsdf {

/// Freiburg relations files (Kümmerle et al. 2009): one relation per line, `t1 t2 x y z roll pitch yaw`
/// (seconds, metres, radians), the pose at t2 in the robot frame at t1; `#` starts a comment line;
/// t2 < t1 is allowed. For 2D only x, y and yaw are used (z, roll, pitch are read and ignored).
/// Free functions; all thread-safe.

/// Parses one line: the relation, or std::nullopt with `*error` empty for a blank or `#` line, or
/// std::nullopt with `*error` saying what is wrong (not 8 values, a value that is not a finite number).
/// Never throws.
std::optional<Relation> ParseRelationLine(std::string_view line, std::string* error);

/// Parses a whole relations text; throws TextFileError(`source_name`:line) on the first malformed line.
std::vector<Relation> ParseRelations(std::string_view contents, const std::string& source_name);

/// Reads a relations file; throws TextFileError if it cannot be read or has a malformed line.
std::vector<Relation> ReadRelations(const std::filesystem::path& path);

}  // namespace wsdf
