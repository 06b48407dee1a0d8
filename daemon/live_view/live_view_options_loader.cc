#include "daemon/live_view/live_view_options_loader.h"

#include "daemon/yaml_fields.h"

namespace wsdf::daemon {

std::vector<std::string> LoadLiveViewOptions(const YAML::Node& node, const std::string& key_path,
                                             LiveViewOptions* options) {
  std::vector<std::string> errors;
  YamlFields fields(node, key_path, &errors);
  fields.Read("enabled", &options->enabled);
  fields.Read("bind_address", &options->bind_address);
  fields.Read("port", &options->port);
  fields.Read("max_clients", &options->max_clients);
  fields.Read("max_client_queue_bytes", &options->max_client_queue_bytes);
  fields.Read("map_period_s", &options->map_period_s);
  fields.Read("map_resolution_m", &options->map_resolution_m);
  fields.Read("map_max_cells", &options->map_max_cells);
  fields.Read("max_trajectory_poses", &options->max_trajectory_poses);
  fields.Read("status_period_s", &options->status_period_s);
  fields.FinishAndValidate(*options);
  return errors;
}

}  // namespace wsdf::daemon
