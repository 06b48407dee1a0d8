#include "core/submaps/submap.h"

#include <cassert>
#include <utility>

namespace wsdf {

Submap::Submap(int id, const Pose2D& T_local_submap, std::unique_ptr<ScanToMapMatcher> matcher,
               const OccupancyGridOptions& grid_options)
    : id_(id), T_local_submap_(T_local_submap), matcher_(std::move(matcher)), grid_(grid_options) {
  assert(matcher_ != nullptr);
}

std::shared_ptr<const Submap> Submap::Restore(int id, const Pose2D& T_local_submap,
                                              std::unique_ptr<ScanToMapMatcher> matcher, OccupancyGrid grid,
                                              std::size_t num_scans) {
  auto submap = std::make_shared<Submap>(id, T_local_submap, std::move(matcher), OccupancyGridOptions{});
  submap->grid_ = std::move(grid);
  submap->num_scans_ = num_scans;
  submap->finished_ = true;
  return submap;
}

void Submap::Insert(std::span<const Eigen::Vector2d> points_sensor, std::span<const double> ranges_m,
                    const Pose2D& T_local_sensor) {
  assert(!finished_ && "a finished submap is immutable");
  matcher_->Insert(points_sensor, ranges_m, T_local_sensor);
  TransformPoints(points_sensor, T_local_sensor, &points_local_);
  grid_.Insert(points_local_, T_local_sensor.translation());
  if (num_scans_ > 0) path_length_m_ += (T_local_sensor.translation() - last_position_local_).norm();
  last_position_local_ = T_local_sensor.translation();
  ++num_scans_;
}

}  // namespace wsdf
