#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "daemon/config/can_config.h"

namespace wsdf {

/// Parses a CAN configuration (see config/can/example.yaml for the schema) strictly: unknown keys, wrong
/// types and invalid values are errors naming the key path, e.g. `messages[1].signals[0].unit: ...`.
/// Omitted keys keep the defaults of CanConfig. Returns nullopt with at least one message in `*errors`
/// on any problem; never throws. Thread-safe.
std::optional<CanConfig> ParseCanConfig(std::string_view yaml_text, std::vector<std::string>* errors);

/// Reads and parses a file; errors are prefixed with the file name.
std::optional<CanConfig> LoadCanConfig(const std::filesystem::path& path, std::vector<std::string>* errors);

}  // namespace wsdf
