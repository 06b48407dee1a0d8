#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace wsdf::daemon {

/// The live view's channels; the value is the channel id advertised to Foxglove clients.
enum class LiveViewChannel : std::uint32_t {
  kPose = 1,        ///< /pose, foxglove.PoseInFrame (T_map_base), every pose.
  kTransforms = 2,  ///< /tf, foxglove.FrameTransform: map→odom and odom→base_link, every pose.
  kScan = 3,        ///< /scan, foxglove.LaserScan in base_link, every pose.
  kMap = 4,         ///< /map, foxglove.Grid, when it changed, at most once per map_period_s.
  kTrajectory = 5,  ///< /trajectory, foxglove.PosesInFrame, with the map.
  kStatus = 6,      ///< /status, wsdf.Status (the pose socket's STATUS object), every status_period_s.
};
inline constexpr std::uint32_t kLiveViewChannelCount = 6;

/// The live view's services (advertiseServices); the value is the service id.
enum class LiveViewService : std::uint32_t {
  kSaveMap = 1,     ///< /save_map {"name": "..."} → {"ok": true, ...the written files}
  kRelocalise = 2,  ///< /relocalise {} → {"ok": true}
  kSetPose = 3,     ///< /set_pose {"x": m, "y": m, "yaw": rad} → {"ok": true}
};

std::optional<LiveViewChannel> LiveViewChannelFromId(std::uint64_t id);

/// The advertise op for every channel, with the schemas (jsonschema) and JSON encoding.
nlohmann::json LiveViewAdvertise();
/// The advertiseServices op, request and response schemas in both the current and the older field names.
nlohmann::json LiveViewAdvertiseServices();
/// The serverInfo op.
nlohmann::json LiveViewServerInfo(std::string_view release);

}  // namespace wsdf::daemon
