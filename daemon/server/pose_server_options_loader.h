#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "daemon/server/pose_server_options.h"

namespace wsdf::daemon {

/// Reads a pose-server section (e.g. the `pose_server` mapping of config/wsdf-slamd.yaml) over the defaults
/// already in `*options`, strictly: unknown keys, wrong types and values that fail
/// PoseServerOptions::Validate() are errors naming the full key path (`key_path` is the section's own path,
/// e.g. "pose_server"). An absent or null node keeps the defaults. Returns the errors (empty = success);
/// never throws. Thread-safe.
std::vector<std::string> LoadPoseServerOptions(const YAML::Node& node, const std::string& key_path,
                                               PoseServerOptions* options);

}  // namespace wsdf::daemon
