#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/localisation/bow_relocalisation_candidate_source.h"
#include "core/localisation/localiser.h"

namespace wsdf {

/// What the `localisation` section configures (localisation-only mode against a saved map): the Localiser's
/// tracking, lost detection and branch-and-bound relocalisation, and the relocalisation by appearance used
/// when a vocabulary is given. Value type.
struct LocalisationConfig {
  LocaliserOptions localiser;
  BowRelocalisationOptions appearance;
};

/// Reads the `localisation` section (config/wsdf.yaml documents every key, its unit and its default) over the
/// defaults already in `*config`, strictly: unknown keys, wrong types and values that fail the options'
/// validation are errors naming their key path. Angles are degrees in the file. Thread-safe.
std::vector<std::string> ReadLocalisationOptions(const YAML::Node& localisation, LocalisationConfig* config);

}  // namespace wsdf
