#include "daemon/front_end_config.h"

#include <algorithm>

#include "daemon/yaml_fields.h"

namespace wsdf {
namespace {

void ReadLoss(YamlFields fields, RobustLoss* loss) {
  std::string kind = loss->kind == RobustLoss::Kind::kHuber    ? "huber"
                     : loss->kind == RobustLoss::Kind::kCauchy ? "cauchy"
                                                               : "none";
  fields.Read("kind", &kind);
  if (!ParseRobustLossKind(kind, &loss->kind)) fields.Error("kind", "expected none, huber or cauchy");
  fields.Read("scale", &loss->scale);
  fields.Finish();
}

void ReadWsdfLm(YamlFields fields, WsdfLmMatcherOptions* options) {
  fields.Read("levels", &options->levels);
  YamlFields map = fields.Child("map");
  map.Read("resolution_m", &options->map.resolution_m);
  map.Read("update_radius_cells", &options->map.update_radius_cells);
  map.Read("min_points_per_fit", &options->map.min_points_per_fit);
  map.Read("deming_error_variance_ratio", &options->map.deming_error_variance_ratio);
  YamlFields weight = map.Child("weight");
  weight.Read("min_distance_m", &options->map.weight.min_distance_m);
  weight.Read("max_distance_m", &options->map.weight.max_distance_m);
  weight.Read("max_weight", &options->map.weight.max_weight);
  weight.Read("skip_ratio", &options->map.weight.skip_ratio);
  weight.Read("max_accumulated_weight", &options->map.weight.max_accumulated_weight);
  weight.Finish();
  map.Finish();
  YamlFields lm = fields.Child("lm");
  lm.Read("max_iterations", &options->lm.max_iterations);
  lm.Read("initial_damping_factor", &options->lm.initial_damping_factor);
  lm.Read("gradient_tolerance", &options->lm.gradient_tolerance);
  lm.Read("step_tolerance", &options->lm.step_tolerance);
  lm.Read("max_damping", &options->lm.max_damping);
  int min_points = static_cast<int>(options->lm.min_points_in_map);
  lm.Read("min_points_in_map", &min_points);
  options->lm.min_points_in_map = static_cast<std::size_t>(std::max(min_points, 0));
  ReadLoss(lm.Child("loss"), &options->lm.loss);
  lm.Finish();
  fields.Finish();
}

void ReadHectorGn(YamlFields fields, HectorGnMatcherOptions* options) {
  fields.Read("levels", &options->levels);
  YamlFields map = fields.Child("map");
  map.Read("resolution_m", &options->map.resolution_m);
  map.Read("hit_probability", &options->map.hit_probability);
  map.Read("miss_probability", &options->map.miss_probability);
  map.Read("max_log_odds", &options->map.max_log_odds);
  map.Finish();
  YamlFields gn = fields.Child("gn");
  gn.Read("coarse_iterations", &options->gn.coarse_iterations);
  gn.Read("fine_iterations", &options->gn.fine_iterations);
  gn.ReadDegrees("max_rotation_step_deg", &options->gn.max_rotation_step_rad);
  gn.Read("step_tolerance", &options->gn.step_tolerance);
  int min_points = static_cast<int>(options->gn.min_points_in_map);
  gn.Read("min_points_in_map", &min_points);
  options->gn.min_points_in_map = static_cast<std::size_t>(std::max(min_points, 0));
  gn.Finish();
  fields.Finish();
}

}  // namespace

std::vector<std::string> ReadFrontEndOptions(const YAML::Node& front_end, FrontEndOptions* options) {
  std::vector<std::string> errors;
  YamlFields fields(front_end, "front_end", &errors);
  std::string kind(ToString(options->kind));
  fields.Read("kind", &kind);
  if (!ParseFrontEndKind(kind, &options->kind)) fields.Error("kind", "expected wsdf-lm or hector-gn");
  fields.Read("use_odometry", &options->use_odometry);
  fields.Read("constant_velocity", &options->constant_velocity);
  fields.Read("try_alternative_predictions", &options->try_alternative_predictions);
  fields.Read("alternative_min_difference_m", &options->alternative_min_difference_m);
  fields.ReadDegrees("alternative_min_difference_deg", &options->alternative_min_difference_rad);
  fields.Read("no_motion_max_odometry_step_m", &options->no_motion_max_odometry_step_m);
  fields.Read("odometry_prior_sigma_m", &options->odometry_prior_sigma_m);
  fields.ReadDegrees("odometry_prior_sigma_deg", &options->odometry_prior_sigma_rad);
  fields.Read("match_prior_translation_weight", &options->match_prior_translation_weight);
  fields.Read("match_prior_rotation_weight", &options->match_prior_rotation_weight);
  fields.Read("match_prior_rotation_falloff_m", &options->match_prior_rotation_falloff_m);
  fields.ReadDegrees("rotation_hypotheses_deg", &options->rotation_hypotheses_rad);
  fields.Read("rotation_hypotheses_min_motion_m", &options->rotation_hypotheses_min_motion_m);
  fields.ReadDegrees("rotation_hypotheses_min_motion_deg", &options->rotation_hypotheses_min_motion_rad);
  YamlFields calibration = fields.Child("odometry_calibration");
  calibration.Read("enabled", &options->odometry_calibration.enabled);
  calibration.Read("min_distance_m", &options->odometry_calibration.min_distance_m);
  calibration.Read("min_step_m", &options->odometry_calibration.min_step_m);
  calibration.Read("max_translation_residual_m", &options->odometry_calibration.max_translation_residual_m);
  calibration.ReadDegrees("max_rotation_residual_deg",
                          &options->odometry_calibration.max_rotation_residual_rad);
  calibration.Read("max_along_track_sigma_ratio", &options->odometry_calibration.max_along_track_sigma_ratio);
  calibration.Read("max_scale_correction", &options->odometry_calibration.max_scale_correction);
  calibration.ReadDegrees("max_heading_bias_deg_per_m",
                          &options->odometry_calibration.max_heading_bias_rad_per_m);
  calibration.Read("max_rotation_scale_correction",
                   &options->odometry_calibration.max_rotation_scale_correction);
  calibration.Finish();
  YamlFields wide = fields.Child("wide_search");
  wide.Read("min_motion_m", &options->wide_search.min_motion_m);
  wide.Read("min_score", &options->wide_search.min_score);
  wide.Read("window_base_m", &options->wide_search.window_base_m);
  wide.Read("window_per_m", &options->wide_search.window_per_m);
  wide.Read("max_window_m", &options->wide_search.max_window_m);
  wide.ReadDegrees("window_deg", &options->wide_search.window_rad);
  wide.Finish();
  fields.Read("max_correction_m", &options->max_correction_m);
  fields.ReadDegrees("max_correction_deg", &options->max_correction_rad);
  YamlFields sensor = fields.Child("sensor_pose");
  double x = options->T_base_sensor.x(), y = options->T_base_sensor.y(), yaw = options->T_base_sensor.yaw();
  sensor.Read("x_m", &x);
  sensor.Read("y_m", &y);
  sensor.ReadDegrees("yaw_deg", &yaw);
  sensor.Finish();
  options->T_base_sensor = Pose2D(x, y, yaw);
  YamlFields filter = fields.Child("scan_filter");
  filter.Read("min_range_m", &options->scan_filter.min_range_m);
  filter.Read("max_range_m", &options->scan_filter.max_range_m);
  filter.Finish();
  YamlFields motion = fields.Child("motion_filter");
  motion.Read("min_distance_m", &options->motion_filter.min_distance_m);
  motion.ReadDegrees("min_angle_deg", &options->motion_filter.min_angle_rad);
  motion.Read("max_interval_s", &options->motion_filter.max_interval_s);
  motion.Finish();
  ReadWsdfLm(fields.Child("wsdf_lm"), &options->wsdf_lm);
  ReadHectorGn(fields.Child("hector_gn"), &options->hector_gn);
  fields.Finish();
  if (errors.empty()) {
    if (std::string error = options->Validate(); !error.empty()) errors.push_back("front_end: " + error);
  }
  return errors;
}

std::vector<std::string> LoadConfigFile(const std::string& path, const std::vector<std::string>& sections,
                                        YAML::Node* root) {
  try {
    *root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return {path + ": " + e.what()};
  }
  std::vector<std::string> errors;
  if (root->IsMap()) {
    for (const auto& entry : *root) {
      const std::string key = entry.first.Scalar();
      if (std::find(sections.begin(), sections.end(), key) == sections.end()) {
        errors.push_back(path + ": " + key + ": unknown section");
      }
    }
  } else if (root->IsDefined() && !root->IsNull()) {
    errors.push_back(path + ": the document: expected a mapping");
  }
  return errors;
}

std::vector<std::string> LoadFrontEndOptionsFile(const std::string& path,
                                                 const std::vector<std::string>& known_sections,
                                                 FrontEndOptions* options) {
  std::vector<std::string> sections = known_sections;
  sections.push_back("front_end");
  YAML::Node root;
  std::vector<std::string> errors = LoadConfigFile(path, sections, &root);
  if (!errors.empty()) return errors;
  errors = ReadFrontEndOptions(root.IsMap() ? root["front_end"] : YAML::Node(), options);
  for (std::string& error : errors) error = path + ": " + error;
  return errors;
}

}  // namespace wsdf
