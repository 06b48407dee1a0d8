#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/front_end/scan_filter.h"
#include "core/map/occupancy_grid.h"
#include "core/matching/probability_grid.h"
#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf::testing {

/// A submap-sized map from real scans: scans [first, last) of a CARMEN log inserted into a 5 cm occupancy
/// grid at their logged (reference) poses. Header-only test and benchmark utility.
inline ProbabilityGrid RealSubmapGrid(const carmen::CarmenLog& log, std::size_t first, std::size_t last) {
  OccupancyGrid occupancy{OccupancyGridOptions{}};
  for (std::size_t i = first; i < last && i < log.scans.size(); ++i) {
    const carmen::CarmenScan& scan = log.scans[i];
    const FilteredScan filtered = FilterScan(scan.scan, ScanFilterOptions{});
    std::vector<Eigen::Vector2d> points_map;
    points_map.reserve(filtered.points_sensor.size());
    for (const Eigen::Vector2d& p : filtered.points_sensor) points_map.push_back(scan.logged_pose * p);
    occupancy.Insert(points_map, scan.logged_pose.translation());
  }
  return ProbabilityGrid::FromOccupancyGrid(occupancy);
}

}  // namespace wsdf::testing
