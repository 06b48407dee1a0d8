#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/stamped_pose2d.h"

namespace wsdf {

/// TUM trajectory files (Sturm et al. 2012): one pose per line, `stamp x y z qx qy qz qw`, seconds,
/// metres and a unit quaternion (Hamilton, qw last); `#` starts a comment line. For 2D poses z = 0 and the
/// quaternion is a rotation about z by the yaw. Free functions; all thread-safe.

/// Formats `poses` as TUM text: stamp with 6 decimals (µs), x and y with 6 decimals (µm), z = 0,
/// qx = qy = 0, qz = sin(yaw/2), qw = cos(yaw/2) with 9 decimals. One '\n'-terminated line per pose.
std::string FormatTumTrajectory(std::span<const StampedPose2D> poses);

/// Writes FormatTumTrajectory(poses) to `path` atomically (WriteFileAtomically). False with `*error` set
/// on failure.
bool WriteTumTrajectory(const std::filesystem::path& path, std::span<const StampedPose2D> poses,
                        std::string* error);

/// Parses one line. Returns the pose, or std::nullopt with `*error` empty for a blank or `#` line, or
/// std::nullopt with `*error` saying what is wrong (not 8 values, a value that is not a finite number, a
/// zero or non-finite quaternion). The yaw is taken from the quaternion (atan2(2(qw qz + qx qy), 1 - 2(qy² +
/// qz²)) of the normalised quaternion); z and any tilt are ignored. Never throws.
std::optional<StampedPose2D> ParseTumLine(std::string_view line, std::string* error);

/// Parses a whole TUM text; throws TextFileError(`source_name`:line) on the first malformed line.
std::vector<StampedPose2D> ParseTumTrajectory(std::string_view contents, const std::string& source_name);

/// Reads a TUM file; throws TextFileError if it cannot be read or has a malformed line.
std::vector<StampedPose2D> ReadTumTrajectory(const std::filesystem::path& path);

}  // namespace wsdf
