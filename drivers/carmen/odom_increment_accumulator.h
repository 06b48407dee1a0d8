#pragma once

#include <cstddef>
#include <optional>

#include "core/common/pose2d.h"

namespace wsdf::carmen {

/// Recovers raw odometry from the `ODOM` lines of a CARMEN log, including the "corrected" logs
/// (REFERENCES.md §2.2) in which the odometry is re-anchored at every corrected scan: the last ODOM before
/// scan k is the odometry prediction at scan k, and the first ODOM after it restarts at the scan's
/// (corrected) logged pose. Only increments between consecutive ODOM lines are raw odometry, except the
/// one step from the last ODOM before a scan to a re-anchoring ODOM after it, which is skipped. So across
/// a scan the recovered increment is inv(first ODOM after scan k) ∘ (last ODOM before scan k+1).
///
/// A step across a laser message is treated as re-anchoring only if the ODOM after it equals the scan's
/// logged pose (within kAnchorTolerance); otherwise (raw logs with ODOM lines) it is composed as usual,
/// so no motion is lost. The accumulated pose starts at the first ODOM pose.
///
/// Not thread-safe; value type.
class OdomIncrementAccumulator {
 public:
  /// Position (m) and yaw (rad) tolerance for recognising a re-anchoring ODOM line.
  static constexpr double kAnchorTolerance = 1e-6;

  /// Feeds one ODOM pose, in file order.
  void AddOdom(const Pose2D& odom_pose);
  /// Marks a laser message whose logged pose is `logged_pose` at this point of the file. Returns the
  /// accumulated odometry pose at the last ODOM before it, or std::nullopt if no ODOM came yet.
  std::optional<Pose2D> AddLaser(const Pose2D& logged_pose);

  /// The accumulated odometry pose so far (std::nullopt before the first ODOM).
  const std::optional<Pose2D>& accumulated() const { return T_odom_robot_; }
  /// ODOM lines recognised as re-anchoring (their step was skipped).
  std::size_t reanchorings() const { return reanchorings_; }

 private:
  bool IsReanchoring(const Pose2D& odom_pose) const;

  std::optional<Pose2D> T_odom_robot_;     // Accumulated raw odometry.
  std::optional<Pose2D> last_odom_;        // Previous ODOM pose as logged.
  std::optional<Pose2D> last_laser_pose_;  // Logged pose of a laser message since the previous ODOM.
  std::size_t reanchorings_ = 0;
};

}  // namespace wsdf::carmen
