#include "daemon/live_view/foxglove_messages.h"

#include <cmath>
#include <cstddef>

#include <nlohmann/json.hpp>

namespace wsdf::daemon {
namespace {

using nlohmann::json;

json Time(std::int64_t stamp_ns) {
  const std::int64_t ns = std::max<std::int64_t>(stamp_ns, 0);
  return {{"sec", ns / 1000000000}, {"nsec", ns % 1000000000}};
}

json Pose(const Pose2D& pose) {
  return {{"position", {{"x", pose.x()}, {"y", pose.y()}, {"z", 0.0}}},
          {"orientation",
           {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(pose.yaw() / 2)}, {"w", std::cos(pose.yaw() / 2)}}}};
}

double Finite(double value) { return std::isfinite(value) ? value : 0.0; }

}  // namespace

std::string PoseInFrameJson(const PoseMessage& pose) {
  return json{{"timestamp", Time(pose.sensor_stamp_ns)},
              {"frame_id", pose.frame_id},
              {"pose", Pose(Pose2D(Finite(pose.x_m), Finite(pose.y_m), Finite(pose.yaw_rad)))}}
      .dump();
}

std::string FrameTransformJson(std::int64_t stamp_ns, std::string_view parent_frame_id,
                               std::string_view child_frame_id, const Pose2D& T_parent_child) {
  const json pose = Pose(T_parent_child);
  return json{{"timestamp", Time(stamp_ns)},
              {"parent_frame_id", parent_frame_id},
              {"child_frame_id", child_frame_id},
              {"translation", pose["position"]},
              {"rotation", pose["orientation"]}}
      .dump();
}

std::string LaserScanJson(std::int64_t stamp_ns, std::string_view frame_id, const LaserScan& scan) {
  json ranges = json::array();
  for (const float range_m : scan.ranges_m) {
    const bool hit = std::isfinite(range_m) && range_m > 0.0f && range_m < scan.range_max_m;
    ranges.push_back(hit ? std::round(static_cast<double>(range_m) * 1000.0) / 1000.0 : 0.0);
  }
  const double count = static_cast<double>(scan.ranges_m.empty() ? 0 : scan.ranges_m.size() - 1);
  return json{{"timestamp", Time(stamp_ns)},
              {"frame_id", frame_id},
              {"pose", Pose(Pose2D())},
              {"start_angle", Finite(scan.angle_min_rad)},
              {"end_angle", Finite(scan.angle_min_rad + count * scan.angle_increment_rad)},
              {"ranges", std::move(ranges)},
              {"intensities", json::array()}}
      .dump();
}

std::string GridJson(std::int64_t stamp_ns, std::string_view frame_id, const LiveMapPicture& picture) {
  return json{{"timestamp", Time(stamp_ns)},
              {"frame_id", frame_id},
              {"pose", Pose(Pose2D(picture.origin_x_m, picture.origin_y_m, 0.0))},
              {"column_count", picture.width},
              {"cell_size", {{"x", picture.resolution_m}, {"y", picture.resolution_m}}},
              {"row_stride", picture.width},
              {"cell_stride", 1},
              {"fields", json::array({{{"name", "occupancy"}, {"offset", 0}, {"type", 1}}})},
              {"data", Base64Encode(picture.cells)}}
      .dump();
}

std::string PosesInFrameJson(std::int64_t stamp_ns, std::string_view frame_id,
                             std::span<const Pose2D> poses) {
  json list = json::array();
  for (const Pose2D& pose : poses) list.push_back(Pose(pose));
  return json{{"timestamp", Time(stamp_ns)}, {"frame_id", frame_id}, {"poses", std::move(list)}}.dump();
}

std::string Base64Encode(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v =
        (std::uint32_t{bytes[i]} << 16) | (std::uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    for (int shift = 18; shift >= 0; shift -= 6) out.push_back(kAlphabet[(v >> shift) & 0x3f]);
  }
  if (const std::size_t left = bytes.size() - i; left > 0) {
    std::uint32_t v = std::uint32_t{bytes[i]} << 16;
    if (left == 2) v |= std::uint32_t{bytes[i + 1]} << 8;
    out.push_back(kAlphabet[(v >> 18) & 0x3f]);
    out.push_back(kAlphabet[(v >> 12) & 0x3f]);
    out.push_back(left == 2 ? kAlphabet[(v >> 6) & 0x3f] : '=');
    out.push_back('=');
  }
  return out;
}

}  // namespace wsdf::daemon
