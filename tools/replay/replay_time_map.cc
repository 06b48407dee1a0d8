#include "tools/replay/replay_time_map.h"

#include <algorithm>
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
  const std::int64_t h = host.time_since_epoch().count();
  if (samples.empty()) return SensorTime(SensorDuration(log_t0_ns + Scale(h - host_t0_ns, speed)));
  // The last sample sent at or before h (the first when h is earlier), extrapolated at `speed` beyond the
  // samples, interpolated between two samples.
  auto next = std::upper_bound(samples.begin(), samples.end(), h,
                               [](std::int64_t value, const auto& sample) { return value < sample.first; });
  if (next == samples.begin())
    return SensorTime(SensorDuration(next->second + Scale(h - next->first, speed)));
  const auto& [h0, l0] = *(next - 1);
  if (next == samples.end()) return SensorTime(SensorDuration(l0 + Scale(h - h0, speed)));
  const auto& [h1, l1] = *next;
  const double fraction = static_cast<double>(h - h0) / static_cast<double>(h1 - h0);
  return SensorTime(SensorDuration(l0 + Scale(l1 - l0, fraction)));
}

SensorTime ReplayTimeMap::LogToHost(SensorTime log) const {
  return SensorTime(
      SensorDuration(host_t0_ns + Scale(log.time_since_epoch().count() - log_t0_ns, 1.0 / speed)));
}

double ReplayTimeMap::HostToLogSeconds(double host_s) const {
  // Epoch seconds as doubles keep ~0.2 µs: rounding to ns first loses nothing more.
  const SensorTime log = HostToLog(SensorTime(SensorDuration(std::llround(host_s * 1e9))));
  return static_cast<double>(log.time_since_epoch().count()) * 1e-9;
}

std::string ReplayTimeMap::ToJson() const {
  const nlohmann::ordered_json json{
      {"host_t0_ns", host_t0_ns}, {"log_t0_ns", log_t0_ns}, {"speed", speed}, {"samples", samples}};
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
    } else if (key == "samples" && value.is_array()) {
      for (const auto& sample : value) {
        if (!sample.is_array() || sample.size() != 2 || !sample[0].is_number_integer() ||
            !sample[1].is_number_integer()) {
          *error = "time map: a sample is [host_ns, log_ns]";
          return std::nullopt;
        }
        map.samples.emplace_back(sample[0].get<std::int64_t>(), sample[1].get<std::int64_t>());
        const std::size_t n = map.samples.size();
        if (n > 1 && (map.samples[n - 1].first < map.samples[n - 2].first ||
                      map.samples[n - 1].second < map.samples[n - 2].second)) {
          *error = "time map: samples out of order";
          return std::nullopt;
        }
      }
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
