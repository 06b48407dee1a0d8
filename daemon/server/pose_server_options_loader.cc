#include "daemon/server/pose_server_options_loader.h"

#include <cstdlib>

#include "daemon/yaml_fields.h"

namespace wsdf::daemon {
namespace {

/// "0660" → 0660; false unless the text is 3 or 4 octal digits.
bool ParseOctalMode(const std::string& text, unsigned* mode) {
  if (text.size() < 3 || text.size() > 4) return false;
  unsigned value = 0;
  for (const char c : text) {
    if (c < '0' || c > '7') return false;
    value = value * 8 + static_cast<unsigned>(c - '0');
  }
  *mode = value;
  return true;
}

}  // namespace

std::vector<std::string> LoadPoseServerOptions(const YAML::Node& node, const std::string& key_path,
                                               PoseServerOptions* options) {
  std::vector<std::string> errors;
  YamlFields fields(node, key_path, &errors);
  fields.Read("unix_socket_path", &options->unix_socket_path);
  std::string mode_text;
  fields.Read("unix_socket_mode", &mode_text);
  if (!mode_text.empty() && !ParseOctalMode(mode_text, &options->unix_socket_mode)) {
    fields.Error("unix_socket_mode", "expected octal permission bits as a string, e.g. \"0660\"");
  }
  fields.Read("tcp_enabled", &options->tcp_enabled);
  fields.Read("tcp_bind_address", &options->tcp_bind_address);
  fields.Read("tcp_port", &options->tcp_port);
  fields.Read("max_clients", &options->max_clients);
  fields.Read("max_request_line_bytes", &options->max_request_line_bytes);
  fields.Read("max_client_buffer_bytes", &options->max_client_buffer_bytes);
  fields.Read("max_subscribe_rate_hz", &options->max_subscribe_rate_hz);
  fields.FinishAndValidate(*options);
  return errors;
}

}  // namespace wsdf::daemon
