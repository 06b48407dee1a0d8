#include "core/relocalisation/query_map_builder.h"

#include <cassert>
#include <cmath>
#include <set>
#include <utility>

#include "core/front_end/scan_filter.h"
#include "core/matching/scan_to_map_matcher.h"

namespace wsdf {

QueryMapOptions QueryMapOptions::ForMap(const FrontEndOptions& map_front_end, double point_spacing_m) {
  QueryMapOptions options;
  options.front_end = map_front_end;
  options.grid = map_front_end.submaps.grid;  // the map's submaps' grid: same resolution as the query's
  options.point_spacing_m = point_spacing_m;
  return options;
}

std::string QueryMapOptions::Validate() const {
  FrontEndOptions fe = front_end;
  fe.submaps.scans_per_submap = 0;
  if (std::string e = fe.Validate(); !e.empty()) return std::string("front_end: ") + e;
  if (std::string e = grid.Validate(); !e.empty()) return std::string("grid: ") + e;
  if (!(point_spacing_m > 0.0) || point_spacing_m > 10.0) return "point_spacing_m must be in (0, 10]";
  return {};
}

QueryMapBuilder::QueryMapBuilder(const QueryMapOptions& options) : options_(options) {
  options_.front_end.submaps.scans_per_submap = 0;
  assert(options_.Validate().empty());
}

QueryMap QueryMapBuilder::Build(std::span<const Scan> window) const {
  QueryMap query;
  FrontEnd front_end(options_.front_end);
  OccupancyGrid grid(options_.grid);
  std::vector<Eigen::Vector2d> points_local;
  std::vector<Eigen::Vector2d> all_points_local;
  for (const Scan& s : window) {
    const std::optional<FrontEndResult> result = front_end.AddScan(s.scan, s.T_odom_base);
    if (!result.has_value()) continue;
    ++query.scans;
    const FilteredScan filtered = FilterScan(s.scan, options_.front_end.scan_filter);
    const Pose2D T_local_sensor = result->T_map_base * options_.front_end.T_base_sensor;
    TransformPoints(filtered.points_sensor, T_local_sensor, &points_local);
    if (result->inserted) {
      grid.Insert(points_local, T_local_sensor.translation());
      ++query.inserted;
    }
    all_points_local.insert(all_points_local.end(), points_local.begin(), points_local.end());
    query.T_local_sensor = T_local_sensor;
  }
  query.grid = ProbabilityGrid::FromOccupancyGrid(grid);
  // Thin the window's points to one per square, in the last sensor frame.
  const Pose2D T_sensor_local = query.T_local_sensor.inverse();
  const double inverse_spacing = 1.0 / options_.point_spacing_m;
  std::set<std::pair<long, long>> taken;
  for (const Eigen::Vector2d& p : all_points_local) {
    const Eigen::Vector2d q = T_sensor_local * p;
    const std::pair<long, long> key(std::lround(std::floor(q.x() * inverse_spacing)),
                                    std::lround(std::floor(q.y() * inverse_spacing)));
    if (taken.insert(key).second) query.points_sensor.push_back(q);
  }
  return query;
}

}  // namespace wsdf
