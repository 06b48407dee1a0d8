#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/front_end/front_end.h"

namespace wsdf {

/// Reads the `front_end` section of a configuration (see config/wsdf.yaml for every key, its unit and its
/// default) over the defaults already in `*options`, strictly: unknown keys, wrong types and values that
/// fail FrontEndOptions::Validate() are errors. Returns the errors (empty = success). Angles are degrees in
/// the file. Thread-safe.
std::vector<std::string> ReadFrontEndOptions(const YAML::Node& front_end, FrontEndOptions* options);

/// Loads a configuration file whose top-level keys must all be in `sections`; the errors (a YAML error, a
/// document that is not a mapping, an unknown section) include the file name. The sections' readers run on
/// `*root` afterwards.
std::vector<std::string> LoadConfigFile(const std::string& path, const std::vector<std::string>& sections,
                                        YAML::Node* root);

/// Loads a whole configuration file and reads its `front_end` section; other top-level sections are left to
/// their own readers (`known_sections` lists the ones that may appear). Errors include the file name.
std::vector<std::string> LoadFrontEndOptionsFile(const std::string& path,
                                                 const std::vector<std::string>& known_sections,
                                                 FrontEndOptions* options);

}  // namespace wsdf
