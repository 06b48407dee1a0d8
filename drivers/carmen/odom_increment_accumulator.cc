#include "drivers/carmen/odom_increment_accumulator.h"

#include <cmath>

namespace wsdf::carmen {

bool OdomIncrementAccumulator::IsReanchoring(const Pose2D& odom_pose) const {
  return last_laser_pose_ &&
         (odom_pose.translation() - last_laser_pose_->translation()).norm() <= kAnchorTolerance &&
         std::abs(NormalizeAngle(odom_pose.yaw() - last_laser_pose_->yaw())) <= kAnchorTolerance;
}

void OdomIncrementAccumulator::AddOdom(const Pose2D& odom_pose) {
  if (!T_odom_robot_) {
    T_odom_robot_ = odom_pose;
  } else if (IsReanchoring(odom_pose)) {
    ++reanchorings_;  // The odometry restarted at the corrected scan pose: that step is not motion.
  } else {
    T_odom_robot_ = *T_odom_robot_ * (last_odom_->inverse() * odom_pose);
  }
  last_odom_ = odom_pose;
  last_laser_pose_.reset();
}

std::optional<Pose2D> OdomIncrementAccumulator::AddLaser(const Pose2D& logged_pose) {
  last_laser_pose_ = logged_pose;
  return T_odom_robot_;
}

}  // namespace wsdf::carmen
