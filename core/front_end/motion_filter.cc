#include "core/front_end/motion_filter.h"

#include <cmath>

namespace wsdf {

std::string MotionFilterOptions::Validate() const {
  if (!(min_distance_m >= 0.0)) return "motion_filter.min_distance_m must be >= 0";
  if (!(min_angle_rad >= 0.0)) return "motion_filter.min_angle_rad must be >= 0";
  if (!(max_interval_s >= 0.0)) return "motion_filter.max_interval_s must be >= 0";
  return {};
}

bool MotionFilter::ShouldInsert(SensorTime stamp, const Pose2D& T_map_base) {
  bool insert = !last_stamp_.has_value();
  if (!insert) {
    const Pose2D delta = last_pose_.inverse() * T_map_base;
    insert = delta.translation().norm() >= options_.min_distance_m ||
             std::abs(delta.yaw()) >= options_.min_angle_rad ||
             (options_.max_interval_s > 0.0 && ToSeconds(stamp - *last_stamp_) >= options_.max_interval_s);
  }
  if (insert) {
    last_stamp_ = stamp;
    last_pose_ = T_map_base;
  }
  return insert;
}

}  // namespace wsdf
