#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/slam/slam_system.h"
#include "daemon/localisation_config.h"
#include "daemon/yaml_fields.h"

namespace wsdf {

/// Reads the `slam` section of a configuration (submaps, the pose graph's constraint weights, loop closure's
/// search and budget; see config/wsdf.yaml for every key, its unit and its default) over the defaults already
/// in `*options`, strictly: unknown keys, wrong types and values that fail SlamSystemOptions' back-end
/// validation are errors naming their key path. Angles are degrees in the file. `options->front_end` is not
/// touched (the `front_end` section's reader fills it). Thread-safe.
std::vector<std::string> ReadSlamOptions(const YAML::Node& slam, SlamSystemOptions* options);

/// Reads a branch-and-bound search (window_x_m, window_y_m, window_yaw_deg, depth, min_score, max_range_m)
/// over the defaults in `*options`; `fields` is the search's mapping (e.g.
/// `slam.loop_closure.branch_and_bound`).
void ReadBranchAndBoundOptions(YamlFields fields, BranchAndBoundOptions* options);

/// Loads a whole configuration file and reads its `front_end` section into `options->front_end` and its
/// `slam` section into the rest of `*options` and, when `localisation` is given, its `localisation`
/// section into it; other top-level sections must be in `known_sections`. Errors include the file name.
std::vector<std::string> LoadSlamOptionsFile(const std::string& path,
                                             const std::vector<std::string>& known_sections,
                                             SlamSystemOptions* options,
                                             LocalisationConfig* localisation = nullptr);

}  // namespace wsdf
