#include "daemon/config/can_config_loader.h"

#include <algorithm>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "daemon/yaml_fields.h"

namespace wsdf {
namespace {

/// A copy of mapping `node` without `key`, so YamlFields can read the scalar keys strictly while the
/// list under `key` is read separately.
YAML::Node Without(const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) return node;
  YAML::Node copy = YAML::Clone(node);
  copy.remove(key);
  return copy;
}

bool Has(const YAML::Node& node, const std::string& key) {
  return node.IsMap() && node[key].IsDefined() && !node[key].IsNull();
}

void Require(const YAML::Node& node, const std::string& path, std::initializer_list<const char*> keys,
             std::vector<std::string>* errors) {
  for (const char* key : keys) {
    if (!Has(node, key)) errors->push_back(path + "." + key + ": required key is missing");
  }
}

/// The list at `node[key]`; an empty node (and an error) when it is missing or not a list.
YAML::Node List(const YAML::Node& node, const std::string& key, const std::string& path,
                std::vector<std::string>* errors) {
  if (!Has(node, key)) {
    errors->push_back(path + ": required list is missing");
    return YAML::Node();
  }
  if (!node[key].IsSequence()) {
    errors->push_back(path + ": expected a list");
    return YAML::Node();
  }
  return node[key];
}

void ReadSignal(const YAML::Node& node, const std::string& path, can::CanSignal* signal,
                std::vector<std::string>* errors) {
  Require(node, path, {"name", "start_bit", "length", "target"}, errors);
  YamlFields fields(node, path, errors);
  fields.Read("name", &signal->name);
  int start_bit = 0, length = 1;
  fields.Read("start_bit", &start_bit);
  fields.Read("length", &length);
  if (start_bit < 0 || start_bit > 511) fields.Error("start_bit", "expected 0..511");
  if (length < 1 || length > 64) fields.Error("length", "expected 1..64 bits");
  signal->start_bit = static_cast<unsigned>(std::clamp(start_bit, 0, 511));
  signal->length_bits = static_cast<unsigned>(std::clamp(length, 1, 64));
  std::string order = "little_endian";
  fields.Read("byte_order", &order);
  if (order == "little_endian") {
    signal->byte_order = can::ByteOrder::kLittleEndian;
  } else if (order == "big_endian") {
    signal->byte_order = can::ByteOrder::kBigEndian;
  } else {
    fields.Error("byte_order", "expected little_endian (DBC @1, Intel) or big_endian (DBC @0, Motorola)");
  }
  fields.Read("signed", &signal->is_signed);
  fields.Read("factor", &signal->factor);
  fields.Read("offset", &signal->offset);
  fields.Read("unit", &signal->unit);
  std::string target = "none";
  fields.Read("target", &target);
  if (const std::optional<can::SignalTarget> parsed = can::ParseSignalTarget(target)) {
    signal->target = *parsed;
  } else {
    fields.Error("target", "unknown target '" + target + "'");
  }
  fields.Finish();
}

void ReadMessage(const YAML::Node& node, const std::string& path, can::CanMessageSpec* message,
                 std::vector<std::string>* errors) {
  Require(node, path, {"name", "id"}, errors);
  YamlFields fields(Without(node, "signals"), path, errors);
  fields.Read("name", &message->name);
  int id = 0, length = static_cast<int>(message->length);
  fields.Read("id", &id);
  fields.Read("extended", &message->extended);
  fields.Read("fd", &message->fd);
  fields.Read("length", &length);
  fields.Read("timeout_s", &message->timeout_s);
  if (id < 0) fields.Error("id", "expected a non-negative identifier");
  if (length < 0 || length > 64) fields.Error("length", "expected 0..64 bytes");
  message->id = static_cast<std::uint32_t>(std::max(id, 0));
  message->length = static_cast<std::size_t>(std::clamp(length, 0, 64));
  fields.Finish();
  const YAML::Node signals = List(node, "signals", path + ".signals", errors);
  for (std::size_t i = 0; i < signals.size(); ++i) {
    ReadSignal(signals[i], path + ".signals[" + std::to_string(i) + "]", &message->signals.emplace_back(),
               errors);
  }
}

void ReadSocket(YamlFields fields, CanConfig* config) {
  fields.Read("interface", &config->socket.interface);
  fields.Read("receive_fd_frames", &config->socket.receive_fd_frames);
  fields.Read("receive_error_frames", &config->socket.receive_error_frames);
  fields.Read("receive_buffer_bytes", &config->socket.receive_buffer_bytes);
  fields.Read("filter_mapped_ids", &config->filter_mapped_ids);
  fields.Finish();
}

void ReadIntegrator(YamlFields fields, odometry::OdometryIntegratorOptions* options) {
  int capacity = static_cast<int>(options->buffer_capacity);
  fields.Read("buffer_capacity", &capacity);
  if (capacity < 2) fields.Error("buffer_capacity", "expected at least 2");
  options->buffer_capacity = static_cast<std::size_t>(std::max(capacity, 2));
  fields.Read("imu_yaw_rate_weight", &options->imu_yaw_rate_weight);
  fields.Read("imu_timeout_s", &options->imu_timeout_s);
  fields.Read("max_step_s", &options->max_step_s);
  fields.Finish();
}

void ReadOdometry(YamlFields fields, CanConfig* config) {
  odometry::WheelOdometryModelOptions& options = config->wheel_odometry;
  std::string kinematics =
      options.kinematics == odometry::WheelKinematics::kAckermann ? "ackermann" : "differential_drive";
  fields.Read("kinematics", &kinematics);
  if (kinematics == "ackermann") {
    options.kinematics = odometry::WheelKinematics::kAckermann;
  } else if (kinematics == "differential_drive") {
    options.kinematics = odometry::WheelKinematics::kDifferentialDrive;
  } else {
    fields.Error("kinematics", "expected ackermann or differential_drive");
  }
  fields.Read("wheelbase_m", &options.ackermann.wheelbase_m);
  fields.ReadDegrees("max_steering_angle_deg", &options.ackermann.max_steering_angle_rad);
  fields.Read("track_width_m", &options.differential_drive.track_width_m);
  fields.Read("steering_timeout_s", &options.steering_timeout_s);
  fields.Read("max_tick_interval_s", &options.max_tick_interval_s);
  YamlFields ticks = fields.Child("ticks");
  int counter_bits = static_cast<int>(options.ticks.counter_bits);
  ticks.Read("counter_bits", &counter_bits);
  if (counter_bits < 1 || counter_bits > 64) ticks.Error("counter_bits", "expected 1..64");
  options.ticks.counter_bits = static_cast<unsigned>(std::clamp(counter_bits, 1, 64));
  ticks.Read("ticks_per_m", &options.ticks.ticks_per_m);
  ticks.Finish();
  ReadIntegrator(fields.Child("integrator"), &config->integrator);
  fields.Finish();
}

void ReadDocument(const YAML::Node& root, CanConfig* config, std::vector<std::string>* errors) {
  YamlFields fields(Without(root, "messages"), "", errors);
  ReadSocket(fields.Child("socket"), config);
  ReadOdometry(fields.Child("odometry"), config);
  fields.Finish();
  const YAML::Node messages = List(root, "messages", "messages", errors);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const std::string path = "messages[" + std::to_string(i) + "]";
    can::CanMessageSpec& message = config->map.messages.emplace_back();
    ReadMessage(messages[i], path, &message, errors);
    if (errors->empty()) {
      if (std::string error = message.Validate(); !error.empty()) errors->push_back(path + ": " + error);
    }
  }
}

}  // namespace

std::optional<CanConfig> ParseCanConfig(std::string_view yaml_text, std::vector<std::string>* errors) {
  const std::size_t errors_before = errors->size();
  std::vector<std::string> found;
  CanConfig config;
  try {
    const YAML::Node root = YAML::Load(std::string(yaml_text));
    if (!root.IsMap()) {
      found.push_back("the document must be a mapping with a 'messages' list");
    } else {
      ReadDocument(root, &config, &found);
    }
  } catch (const YAML::Exception& e) {
    found.push_back(std::string("YAML: ") + e.what());
  }
  if (found.empty()) {
    if (std::string error = config.Validate(); !error.empty()) found.push_back(error);
  }
  errors->insert(errors->end(), found.begin(), found.end());
  if (errors->size() != errors_before) return std::nullopt;
  return config;
}

std::optional<CanConfig> LoadCanConfig(const std::filesystem::path& path, std::vector<std::string>* errors) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    errors->push_back(path.string() + ": cannot open");
    return std::nullopt;
  }
  std::string text;
  for (std::string line; std::getline(file, line);) text += line + '\n';
  std::vector<std::string> found;
  std::optional<CanConfig> config = ParseCanConfig(text, &found);
  for (const std::string& error : found) errors->push_back(path.string() + ": " + error);
  return config;
}

}  // namespace wsdf
