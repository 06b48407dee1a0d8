#include "daemon/slam_config.h"

#include <cstddef>

#include "daemon/front_end_config.h"
#include "daemon/yaml_fields.h"

namespace wsdf {
namespace {

void ReadVoxelFilter(YamlFields fields, AdaptiveVoxelFilterOptions* options) {
  fields.Read("max_length_m", &options->max_length_m);
  fields.ReadCount("min_num_points", 0, &options->min_num_points);
  fields.Finish();
}

}  // namespace

void ReadBranchAndBoundOptions(YamlFields fields, BranchAndBoundOptions* options) {
  fields.Read("window_x_m", &options->window_x_m);
  fields.Read("window_y_m", &options->window_y_m);
  fields.ReadDegrees("window_yaw_deg", &options->window_yaw_rad);
  fields.Read("depth", &options->branch_and_bound_depth);
  fields.Read("min_score", &options->min_score);
  fields.Read("max_range_m", &options->max_range_m);
  fields.Finish();
}

std::vector<std::string> ReadSlamOptions(const YAML::Node& slam, SlamSystemOptions* options) {
  std::vector<std::string> errors;
  YamlFields fields(slam, "slam", &errors);
  fields.Read("scans_per_submap", &options->default_scans_per_submap);
  if (options->default_scans_per_submap < 2) fields.Error("scans_per_submap", "must be >= 2");
  fields.Read("submap_min_path_length_m", &options->default_submap_min_path_length_m);
  if (!(options->default_submap_min_path_length_m >= 0.0))
    fields.Error("submap_min_path_length_m", "must be >= 0");
  fields.Read("max_scans_per_submap", &options->default_max_scans_per_submap);
  if (options->default_submap_min_path_length_m > 0.0 &&
      options->default_max_scans_per_submap < options->default_scans_per_submap)
    fields.Error("max_scans_per_submap", "must be >= scans_per_submap");
  fields.Read("submap_max_path_length_m", &options->default_submap_max_path_length_m);
  if (!(options->default_submap_max_path_length_m >= 0.0))
    fields.Error("submap_max_path_length_m", "must be >= 0");
  else if (options->default_submap_max_path_length_m > 0.0 &&
           options->default_submap_max_path_length_m < options->default_submap_min_path_length_m)
    fields.Error("submap_max_path_length_m", "must be >= submap_min_path_length_m");
  fields.Read("min_scans_per_submap", &options->default_min_scans_per_submap);
  if (options->default_min_scans_per_submap < 2) fields.Error("min_scans_per_submap", "must be >= 2");
  SlamBackEndOptions& b = options->back_end;
  YamlFields graph = fields.Child("pose_graph");
  graph.Read("intra_submap_sigma_m", &b.intra_submap_sigma_m);
  graph.ReadDegrees("intra_submap_sigma_deg", &b.intra_submap_sigma_rad);
  graph.Read("intra_submap_max_anisotropy", &b.intra_submap_max_anisotropy);
  graph.Read("loop_closure_sigma_m", &b.loop_closure_sigma_m);
  graph.ReadDegrees("loop_closure_sigma_deg", &b.loop_closure_sigma_rad);
  std::string loss = b.loop_closure_loss == LoopClosureLoss::kHuber ? "huber" : "cauchy";
  graph.Read("loop_closure_loss", &loss);
  if (loss == "huber") {
    b.loop_closure_loss = LoopClosureLoss::kHuber;
  } else if (loss == "cauchy") {
    b.loop_closure_loss = LoopClosureLoss::kCauchy;
  } else {
    graph.Error("loop_closure_loss", "expected huber or cauchy");
  }
  graph.Read("loop_closure_loss_scale", &b.loop_closure_loss_scale);
  graph.Read("loop_closure_max_residual_sigmas", &b.loop_closure_max_residual_sigmas);
  graph.Read("odometry_sigma_m", &b.odometry_sigma_m);
  graph.Read("odometry_sigma_per_m", &b.odometry_sigma_per_m);
  graph.ReadDegrees("odometry_sigma_deg", &b.odometry_sigma_rad);
  graph.ReadDegrees("odometry_sigma_deg_per_m", &b.odometry_sigma_rad_per_m);
  graph.Read("optimize_every_n_nodes", &b.optimize_every_n_nodes);
  graph.Read("max_optimizer_iterations", &b.max_optimizer_iterations);
  graph.Read("max_optimizer_time_s", &b.max_optimizer_time_s);
  graph.Finish();
  YamlFields loop = fields.Child("loop_closure");
  loop.Read("search_distance_m", &b.loop_closure_search_distance_m);
  loop.Read("every_n_nodes", &b.loop_closure_every_n_nodes);
  loop.Read("max_candidates_per_node", &b.max_candidates_per_node);
  loop.Read("min_node_separation", &b.min_loop_node_separation);
  loop.Read("max_refinement_correction_m", &b.max_refinement_correction_m);
  loop.Read("refinement_levels", &b.loop_closure_refinement_levels);
  loop.Read("tracked_path_m", &b.tracked_loop_closure_path_m);
  loop.Read("tracked_window_m", &b.tracked_window_m);
  loop.ReadDegrees("tracked_window_yaw_deg", &b.tracked_window_yaw_rad);
  ReadBranchAndBoundOptions(loop.Child("branch_and_bound"), &b.loop_closure);
  ReadVoxelFilter(loop.Child("voxel_filter"), &b.loop_closure_voxel_filter);
  loop.Finish();
  fields.Finish();
  if (errors.empty()) {
    if (std::string error = b.Validate(); !error.empty()) errors.push_back("slam: " + error);
  }
  return errors;
}

std::vector<std::string> LoadSlamOptionsFile(const std::string& path,
                                             const std::vector<std::string>& known_sections,
                                             SlamSystemOptions* options, LocalisationConfig* localisation) {
  std::vector<std::string> sections = known_sections;
  sections.push_back("front_end");
  sections.push_back("slam");
  if (localisation != nullptr) sections.push_back("localisation");
  YAML::Node root;
  std::vector<std::string> errors = LoadConfigFile(path, sections, &root);
  if (!errors.empty()) return errors;
  const bool map = root.IsMap();
  errors = ReadFrontEndOptions(map ? root["front_end"] : YAML::Node(), &options->front_end);
  if (errors.empty()) errors = ReadSlamOptions(map ? root["slam"] : YAML::Node(), options);
  if (errors.empty() && localisation != nullptr)
    errors = ReadLocalisationOptions(map ? root["localisation"] : YAML::Node(), localisation);
  for (std::string& error : errors) error = path + ": " + error;
  return errors;
}

}  // namespace wsdf
