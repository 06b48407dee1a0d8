#include "daemon/files/tum_trajectory_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "daemon/atomic_file_writer.h"
#include "daemon/files/text_file_lines.h"

namespace wsdf {
namespace {

constexpr std::array<const char*, 8> kFieldNames = {"stamp", "x", "y", "z", "qx", "qy", "qz", "qw"};
constexpr double kMinQuaternionNorm = 1e-9;

void AppendLine(const StampedPose2D& pose, std::string* out) {
  std::array<char, 160> line{};
  const double half_yaw = 0.5 * pose.pose.yaw();
  const int length = std::snprintf(line.data(), line.size(), "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", pose.stamp_s,
                                   pose.pose.x(), pose.pose.y(), std::sin(half_yaw), std::cos(half_yaw));
  if (length > 0) out->append(line.data(), std::min(static_cast<std::size_t>(length), line.size() - 1));
}

}  // namespace

std::string FormatTumTrajectory(std::span<const StampedPose2D> poses) {
  std::string out;
  out.reserve(poses.size() * 64);
  for (const StampedPose2D& pose : poses) AppendLine(pose, &out);
  return out;
}

bool WriteTumTrajectory(const std::filesystem::path& path, std::span<const StampedPose2D> poses,
                        std::string* error) {
  return WriteFileAtomically(path, FormatTumTrajectory(poses), error);
}

std::optional<StampedPose2D> ParseTumLine(std::string_view line, std::string* error) {
  std::array<double, 8> values{};
  if (!ParseNumberFields(line, kFieldNames, values, error)) return std::nullopt;
  const auto [stamp, x, y, z, qx, qy, qz, qw] = values;
  static_cast<void>(z);
  const double norm = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  if (!(norm > kMinQuaternionNorm) || !std::isfinite(norm)) {
    *error = "quaternion has zero or non-finite length";
    return std::nullopt;
  }
  // atan2(2(qw qz + qx qy), 1 - 2(qy² + qz²)) of the normalised quaternion, written scale-free.
  const double yaw_rad = std::atan2(2.0 * (qw * qz + qx * qy), qw * qw + qx * qx - qy * qy - qz * qz);
  return StampedPose2D{stamp, Pose2D(x, y, yaw_rad)};
}

std::vector<StampedPose2D> ParseTumTrajectory(std::string_view contents, const std::string& source_name) {
  std::vector<StampedPose2D> poses;
  ParseTextLines(contents, source_name, ParseTumLine,
                 [&poses](StampedPose2D pose) { poses.push_back(pose); });
  return poses;
}

std::vector<StampedPose2D> ReadTumTrajectory(const std::filesystem::path& path) {
  return ParseTumTrajectory(ReadTextFile(path), path.string());
}

}  // namespace wsdf
