#include "daemon/live_view/live_view_channels.h"

#include "daemon/live_view/foxglove_schemas.h"

namespace wsdf::daemon {
namespace {

using nlohmann::json;

struct ChannelInfo {
  LiveViewChannel channel;
  const char* topic;
  const char* schema_name;
};

constexpr ChannelInfo kChannels[] = {
    {LiveViewChannel::kPose, "/pose", "foxglove.PoseInFrame"},
    {LiveViewChannel::kTransforms, "/tf", "foxglove.FrameTransform"},
    {LiveViewChannel::kScan, "/scan", "foxglove.LaserScan"},
    {LiveViewChannel::kMap, "/map", "foxglove.Grid"},
    {LiveViewChannel::kTrajectory, "/trajectory", "foxglove.PosesInFrame"},
    {LiveViewChannel::kStatus, "/status", "wsdf.Status"},
};

constexpr const char* kStatusSchema =
    R"json({"title":"wsdf.Status","description":"wsdf-slamd's status: the pose socket's STATUS object (docs/PROTOCOL.md)","type":"object","properties":{"state":{"type":"string"},"uptime_s":{"type":"number"}},"required":["state"]})json";

std::string_view SchemaOf(LiveViewChannel channel) {
  switch (channel) {
    case LiveViewChannel::kPose:
      return FoxgloveSchema(FoxgloveSchemaName::kPoseInFrame);
    case LiveViewChannel::kTransforms:
      return FoxgloveSchema(FoxgloveSchemaName::kFrameTransform);
    case LiveViewChannel::kScan:
      return FoxgloveSchema(FoxgloveSchemaName::kLaserScan);
    case LiveViewChannel::kMap:
      return FoxgloveSchema(FoxgloveSchemaName::kGrid);
    case LiveViewChannel::kTrajectory:
      return FoxgloveSchema(FoxgloveSchemaName::kPosesInFrame);
    case LiveViewChannel::kStatus:
      return kStatusSchema;
  }
  return "{}";
}

json Definition(std::string schema_name, json schema) {
  return {{"encoding", "json"},
          {"schemaName", std::move(schema_name)},
          {"schemaEncoding", "jsonschema"},
          {"schema", schema.dump()}};
}

json Service(LiveViewService id, const char* name, const char* type, const json& request_schema) {
  const json response_schema = {
      {"type", "object"},
      {"properties", {{"ok", {{"type", "boolean"}}}}},
      {"required", {"ok"}},
  };
  return {{"id", static_cast<std::uint32_t>(id)},
          {"name", name},
          {"type", type},
          {"request", Definition(std::string(type) + "_Request", request_schema)},
          {"response", Definition(std::string(type) + "_Response", response_schema)},
          {"requestSchema", request_schema.dump()},
          {"responseSchema", response_schema.dump()}};
}

}  // namespace

std::optional<LiveViewChannel> LiveViewChannelFromId(std::uint64_t id) {
  if (id < 1 || id > kLiveViewChannelCount) return std::nullopt;
  return static_cast<LiveViewChannel>(id);
}

json LiveViewAdvertise() {
  json channels = json::array();
  for (const ChannelInfo& info : kChannels) {
    channels.push_back({{"id", static_cast<std::uint32_t>(info.channel)},
                        {"topic", info.topic},
                        {"encoding", "json"},
                        {"schemaName", info.schema_name},
                        {"schema", std::string(SchemaOf(info.channel))},
                        {"schemaEncoding", "jsonschema"}});
  }
  return {{"op", "advertise"}, {"channels", std::move(channels)}};
}

json LiveViewAdvertiseServices() {
  const json save = {{"type", "object"},
                     {"properties", {{"name", {{"type", "string"}, {"pattern", "^[A-Za-z0-9_-]{1,64}$"}}}}},
                     {"required", {"name"}}};
  const json empty = {{"type", "object"}};
  const json number = {{"type", "number"}};
  const json set_pose = {{"type", "object"},
                         {"properties", {{"x", number}, {"y", number}, {"yaw", number}}},
                         {"required", {"x", "y", "yaw"}}};
  return {{"op", "advertiseServices"},
          {"services",
           {Service(LiveViewService::kSaveMap, "/save_map", "wsdf.SaveMap", save),
            Service(LiveViewService::kRelocalise, "/relocalise", "wsdf.Relocalise", empty),
            Service(LiveViewService::kSetPose, "/set_pose", "wsdf.SetPose", set_pose)}}};
}

json LiveViewServerInfo(std::string_view release) {
  return {{"op", "serverInfo"},
          {"name", "wsdf-slamd"},
          {"capabilities", {"services"}},
          {"supportedEncodings", {"json"}},
          {"metadata", {{"release", std::string(release)}}}};
}

}  // namespace wsdf::daemon
