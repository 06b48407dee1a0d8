#pragma once

#include <string>
#include <string_view>

namespace wsdf {

/// The wsdf-slam version (the project() VERSION in CMakeLists.txt).
std::string_view WsdfVersion();
/// The git commit the build was configured from ("abcdef123456", "-dirty" appended when the work tree had
/// uncommitted changes, "unknown" outside a git checkout). Recorded when CMake configures the build.
std::string_view WsdfGitCommit();
/// What every program prints for --version: "PROGRAM VERSION (git COMMIT)".
std::string VersionLine(std::string_view program);

}  // namespace wsdf
