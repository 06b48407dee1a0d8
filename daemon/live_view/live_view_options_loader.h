#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "daemon/live_view/live_view_options.h"

namespace wsdf::daemon {

/// Reads the `live_view` section of config/wsdf-slamd.yaml over the defaults in `*options`, strictly:
/// unknown keys, wrong types and values that fail LiveViewOptions::Validate() are errors naming the full key
/// path. An absent or null node keeps the defaults (off). Returns the errors (empty = success); never throws.
std::vector<std::string> LoadLiveViewOptions(const YAML::Node& node, const std::string& key_path,
                                             LiveViewOptions* options);

}  // namespace wsdf::daemon
