#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "daemon/config/daemon_config.h"

namespace wsdf {

/// Parses a wsdf-slamd configuration (config/wsdf-slamd.yaml documents every key) strictly: an unknown
/// key, a wrong type or an out-of-range value is an error naming its key path (`lidar.msop_port: ...`).
/// Omitted keys keep the defaults of DaemonConfig. The `front_end` section goes through the front-end
/// reader (daemon/front_end_config), `pose_server` through the pose server's loader, and `can.config_file`
/// (relative to `base_directory`) is loaded with the CAN loader. Returns nullopt with at least one message
/// in `*errors` on any problem; never throws. Opens no socket. Thread-safe.
std::optional<DaemonConfig> ParseDaemonConfig(std::string_view yaml_text,
                                              const std::filesystem::path& base_directory,
                                              std::vector<std::string>* errors);

/// Reads and parses a file (relative CAN paths resolve against its directory); errors start with its name.
std::optional<DaemonConfig> LoadDaemonConfig(const std::filesystem::path& path,
                                             std::vector<std::string>* errors);

/// The effective configuration as YAML-like `key: value` lines, for the start-up log.
std::string DescribeDaemonConfig(const DaemonConfig& config);

}  // namespace wsdf
