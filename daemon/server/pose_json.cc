#include "daemon/server/pose_json.h"

#include <cmath>
#include <string_view>

namespace wsdf::daemon {
namespace {

void SetIfFinite(nlohmann::json& object, std::string_view key, double value) {
  if (std::isfinite(value)) object[std::string(key)] = value;
}

double NsToSeconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

nlohmann::json PoseToJson(const PoseMessage& pose) {
  nlohmann::json object = {
      {"class", "POSE"},
      {"seq", pose.seq},
      {"sensor_stamp_ns", pose.sensor_stamp_ns},
      {"sensor_stamp_s", NsToSeconds(pose.sensor_stamp_ns)},
      {"host_stamp_ns", pose.host_stamp_ns},
      {"host_stamp_s", NsToSeconds(pose.host_stamp_ns)},
      {"frame_id", pose.frame_id},
      {"odom_frame_id", pose.odom_frame_id},
      {"child_frame_id", pose.child_frame_id},
  };
  SetIfFinite(object, "x", pose.x_m);
  SetIfFinite(object, "y", pose.y_m);
  SetIfFinite(object, "yaw", pose.yaw_rad);
  nlohmann::json map_odom = nlohmann::json::object();
  SetIfFinite(map_odom, "x", pose.odom_x_m);
  SetIfFinite(map_odom, "y", pose.odom_y_m);
  SetIfFinite(map_odom, "yaw", pose.odom_yaw_rad);
  object["T_map_odom"] = std::move(map_odom);
  bool covariance_finite = true;
  for (const double value : pose.covariance) covariance_finite = covariance_finite && std::isfinite(value);
  if (covariance_finite) object["covariance"] = pose.covariance;
  object["state"] = ToString(pose.state);
  SetIfFinite(object, "match_score", pose.match_score);
  return object;
}

std::string ToProtocolLine(const nlohmann::json& object) {
  // `class` first, then `id`, then the rest in name order: easier to read in a terminal and in logs.
  nlohmann::ordered_json ordered = nlohmann::ordered_json::object();
  if (object.is_object()) {
    for (const char* key : {"class", "id"}) {
      if (const auto it = object.find(key); it != object.end()) ordered[key] = *it;
    }
    for (const auto& [key, value] : object.items()) {
      if (key != "class" && key != "id") ordered[key] = value;
    }
  } else {
    ordered = object;
  }
  std::string line = ordered.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  line.push_back('\n');
  return line;
}

}  // namespace wsdf::daemon
