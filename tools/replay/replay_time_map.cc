#include "tools/replay/replay_time_map.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "daemon/atomic_file_writer.h"

namespace wsdf::replay {
namespace {

std::int64_t Scale(std::int64_t duration_ns, double factor) {
  return static_cast<std::int64_t>(std::llround(static_cast<double>(duration_ns) * factor));
}

}  // namespace

SensorTime ReplayTimeMap::HostToLog(SensorTime host) const {
  return SensorTime(SensorDuration(log_t0_ns + Scale(host.time_since_epoch().count() - host_t0_ns, speed)));
}

SensorTime ReplayTimeMap::LogToHost(SensorTime log) const {
  return SensorTime(
      SensorDuration(host_t0_ns + Scale(log.time_since_epoch().count() - log_t0_ns, 1.0 / speed)));
}

double ReplayTimeMap::HostToLogSeconds(double host_s) const {
  // Differences first: epoch seconds as doubles keep only ~0.2 µs, the offsets keep ns.
  const double host_offset_s = host_s - static_cast<double>(host_t0_ns) * 1e-9;
  return static_cast<double>(log_t0_ns) * 1e-9 + host_offset_s * speed;
}

std::string ReplayTimeMap::ToJson() const {
  const nlohmann::ordered_json json{{"host_t0_ns", host_t0_ns}, {"log_t0_ns", log_t0_ns}, {"speed", speed}};
  return json.dump() + "\n";
}

std::optional<ReplayTimeMap> ReplayTimeMap::FromJson(const std::string& text, std::string* error) {
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object()) {
    *error = "a time map is a JSON object";
    return std::nullopt;
  }
  ReplayTimeMap map;
  for (const auto& [key, value] : json.items()) {
    if (key == "host_t0_ns" && value.is_number_integer()) {
      map.host_t0_ns = value.get<std::int64_t>();
    } else if (key == "log_t0_ns" && value.is_number_integer()) {
      map.log_t0_ns = value.get<std::int64_t>();
    } else if (key == "speed" && value.is_number()) {
      map.speed = value.get<double>();
    } else {
      *error = "time map: unknown key or wrong type: " + key;
      return std::nullopt;
    }
  }
  if (!(json.contains("host_t0_ns") && json.contains("log_t0_ns") && json.contains("speed"))) {
    *error = "time map: host_t0_ns, log_t0_ns and speed are all needed";
    return std::nullopt;
  }
  if (!(std::isfinite(map.speed) && map.speed > 0.0)) {
    *error = "time map: speed must be a positive number";
    return std::nullopt;
  }
  return map;
}

bool ReplayTimeMap::Write(const std::filesystem::path& path, std::string* error) const {
  return WriteFileAtomically(path, ToJson(), error);
}

std::optional<ReplayTimeMap> ReplayTimeMap::Read(const std::filesystem::path& path, std::string* error) {
  std::ifstream input(path);
  if (!input) {
    *error = "cannot read " + path.string();
    return std::nullopt;
  }
  std::ostringstream text;
  text << input.rdbuf();
  std::optional<ReplayTimeMap> map = FromJson(text.str(), error);
  if (!map) *error = path.string() + ": " + *error;
  return map;
}

}  // namespace wsdf::replay
