#include "core/slam/slam_system.h"

#include <cassert>
#include <utility>

#include "core/front_end/scan_filter.h"

namespace wsdf {

std::string SlamSystemOptions::Validate() const {
  if (default_scans_per_submap < 2) return "default_scans_per_submap must be >= 2";
  // The front-end as the system builds it, so that SubmapOptions::Validate() judges the default_* values.
  if (std::string error = SlamSystem::WithSubmaps(*this).Validate(); !error.empty()) return error;
  return back_end.Validate();
}

FrontEndOptions SlamSystem::WithSubmaps(const SlamSystemOptions& options) {
  FrontEndOptions front_end = options.front_end;
  if (!front_end.submaps.enabled()) {
    front_end.submaps.scans_per_submap = options.default_scans_per_submap;
    front_end.submaps.min_path_length_m = options.default_submap_min_path_length_m;
    front_end.submaps.max_scans_per_submap = options.default_max_scans_per_submap;
    front_end.submaps.max_path_length_m = options.default_submap_max_path_length_m;
    front_end.submaps.min_scans_per_submap = options.default_min_scans_per_submap;
  }
  return front_end;
}

SlamSystem::SlamSystem(const SlamSystemOptions& options)
    : front_end_(WithSubmaps(options)), back_end_(options.back_end) {
  assert(options.Validate().empty());
}

std::optional<SlamScanResult> SlamSystem::AddScan(const LaserScan& scan,
                                                  const std::optional<Pose2D>& T_odom_base) {
  std::optional<FrontEndResult> front_end = front_end_.AddScan(scan, T_odom_base);
  if (!front_end.has_value()) return std::nullopt;
  SlamScanResult result;
  result.front_end = std::move(*front_end);
  result.T_global_base = back_end_.T_global_local() * result.front_end.T_map_base;
  if (result.front_end.inserted) {
    back_end_.AddNode(MakeNode(scan, T_odom_base, result.front_end, front_end_.options()));
    result.node = nodes_++;
  }
  return result;
}

SlamNode SlamSystem::MakeNode(const LaserScan& scan, const std::optional<Pose2D>& T_odom_base,
                              const FrontEndResult& result, const FrontEndOptions& front_end_options) {
  SlamNode node;
  node.stamp = scan.stamp;
  node.T_local_base = result.T_map_base;
  node.T_odom_base = T_odom_base;
  if (result.matched && result.match.usable()) {
    node.match_translation_covariance = result.match.covariance.topLeftCorner<2, 2>();
  }
  node.T_base_sensor = front_end_options.T_base_sensor;
  FilteredScan filtered = FilterScan(scan, front_end_options.scan_filter);
  node.points_sensor = std::move(filtered.points_sensor);
  node.ranges_m = std::move(filtered.ranges_m);
  node.submaps = result.submap_insertion.submaps;
  node.finished = result.submap_insertion.finished;
  return node;
}

SlamState SlamSystem::ExportState() const {
  SlamState state;
  state.front_end = front_end_.options();
  back_end_.ExportState(&state);
  return state;
}

}  // namespace wsdf
