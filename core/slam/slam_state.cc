#include "core/slam/slam_state.h"

#include <cstdio>
#include <utility>

namespace wsdf {
namespace {

using NamedValues = std::vector<std::pair<std::string, double>>;

void AddOccupancy(const std::string& prefix, const OccupancyGridOptions& grid, NamedValues* values) {
  values->emplace_back(prefix + ".resolution_m", grid.resolution_m);
  values->emplace_back(prefix + ".hit_probability", grid.hit_probability);
  values->emplace_back(prefix + ".miss_probability", grid.miss_probability);
  values->emplace_back(prefix + ".max_log_odds", grid.max_log_odds);
}

/// Every map-shaping option as a number, in a fixed order.
NamedValues MapShapeValues(const FrontEndOptions& o) {
  const WsdfMapOptions& w = o.wsdf_lm.map;
  NamedValues values{
      {"kind", o.kind == FrontEndKind::kWsdfLm ? 0.0 : 1.0},
      {"wsdf_lm.levels", o.wsdf_lm.levels},
      {"wsdf_lm.map.resolution_m", w.resolution_m},
      {"wsdf_lm.map.update_radius_cells", w.update_radius_cells},
      {"wsdf_lm.map.min_points_per_fit", w.min_points_per_fit},
      {"wsdf_lm.map.deming_error_variance_ratio", w.deming_error_variance_ratio},
      {"wsdf_lm.map.weight.min_distance_m", w.weight.min_distance_m},
      {"wsdf_lm.map.weight.max_distance_m", w.weight.max_distance_m},
      {"wsdf_lm.map.weight.max_weight", w.weight.max_weight},
      {"wsdf_lm.map.weight.skip_ratio", w.weight.skip_ratio},
      {"wsdf_lm.map.weight.max_accumulated_weight", w.weight.max_accumulated_weight},
      {"hector_gn.levels", o.hector_gn.levels},
      {"submaps.scans_per_submap", o.submaps.scans_per_submap},
      {"submaps.min_path_length_m", o.submaps.min_path_length_m},
      {"submaps.max_scans_per_submap", o.submaps.max_scans_per_submap},
      {"submaps.max_path_length_m", o.submaps.max_path_length_m},
      {"submaps.min_scans_per_submap", o.submaps.min_scans_per_submap},
      {"T_base_sensor.x", o.T_base_sensor.x()},
      {"T_base_sensor.y", o.T_base_sensor.y()},
      {"T_base_sensor.yaw", o.T_base_sensor.yaw()},
  };
  AddOccupancy("hector_gn.map", o.hector_gn.map, &values);
  AddOccupancy("submaps.grid", o.submaps.grid, &values);
  return values;
}

}  // namespace

std::string MapShapeDifference(const FrontEndOptions& a, const FrontEndOptions& b) {
  if (a.kind != b.kind)
    return "front_end.kind: " + std::string(ToString(a.kind)) + " vs " + std::string(ToString(b.kind));
  const NamedValues va = MapShapeValues(a), vb = MapShapeValues(b);
  for (std::size_t i = 0; i < va.size(); ++i) {
    if (va[i].second == vb[i].second) continue;
    char text[160];
    std::snprintf(text, sizeof(text), "front_end.%s: %.17g vs %.17g", va[i].first.c_str(), va[i].second,
                  vb[i].second);
    return text;
  }
  return {};
}

FrontEndOptions WithMapShape(const FrontEndOptions& base, const FrontEndOptions& map) {
  FrontEndOptions result = base;
  result.kind = map.kind;
  result.wsdf_lm.map = map.wsdf_lm.map;
  result.wsdf_lm.levels = map.wsdf_lm.levels;
  result.hector_gn.map = map.hector_gn.map;
  result.hector_gn.levels = map.hector_gn.levels;
  result.submaps = map.submaps;
  result.T_base_sensor = map.T_base_sensor;
  return result;
}

}  // namespace wsdf
