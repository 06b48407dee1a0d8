#include "daemon/localisation_config.h"

#include "daemon/slam_config.h"
#include "daemon/yaml_fields.h"

namespace wsdf {
std::vector<std::string> ReadLocalisationOptions(const YAML::Node& localisation, LocalisationConfig* config) {
  std::vector<std::string> errors;
  YamlFields fields(localisation, "localisation", &errors);
  LocaliserOptions& l = config->localiser;
  fields.Read("submaps_per_scan", &l.submaps_per_scan);
  fields.Read("min_score", &l.min_score);
  fields.Read("max_correction_m", &l.max_correction_m);
  fields.ReadDegrees("max_correction_deg", &l.max_correction_rad);
  fields.Read("lost_after_scans", &l.lost_after_scans);
  fields.Read("confirm_scans", &l.confirm_scans);
  fields.Read("use_odometry", &l.use_odometry);
  YamlFields relocalisation = fields.Child("relocalisation");
  relocalisation.ReadCount("candidates_per_scan", 1, &l.relocalisation_candidates_per_scan);
  relocalisation.Read("search_distance_m", &l.relocalisation_search_distance_m);
  ReadBranchAndBoundOptions(relocalisation.Child("branch_and_bound"), &l.relocalisation);
  relocalisation.Finish();
  YamlFields appearance = fields.Child("appearance");
  BowRelocalisationOptions& a = config->appearance;
  appearance.ReadCount("window_scans", 1, &a.window_scans);
  appearance.ReadCount("min_window_scans", 1, &a.min_window_scans);
  appearance.Read("point_spacing_m", &a.point_spacing_m);
  appearance.Read("top_k", &a.relocaliser.top_k);
  appearance.Read("max_verified", &a.relocaliser.max_verified);
  appearance.Read("accept_score", &a.relocaliser.accept_score);
  appearance.Read("ambiguity_margin", &a.relocaliser.ambiguity_margin);
  appearance.Read("corroboration_min_score", &a.relocaliser.corroboration_min_score);
  appearance.Read("min_query_features", &a.relocaliser.min_query_features);
  appearance.Read("whole_submap_candidates", &a.relocaliser.whole_submap_candidates);
  appearance.Finish();
  fields.Finish();
  if (errors.empty()) {
    if (std::string error = l.Validate(); !error.empty()) errors.push_back("localisation: " + error);
    if (std::string error = a.Validate(); !error.empty())
      errors.push_back("localisation.appearance: " + error);
  }
  return errors;
}

}  // namespace wsdf
