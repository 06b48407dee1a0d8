#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace wsdf::daemon {

/// Where the daemon stands with respect to its map (sent with every pose).
enum class TrackingState {
  kInitialising,  ///< No scan matched yet (waiting for the LiDAR, or the first scan).
  kTracking,      ///< Scans match the map.
  kLost,          ///< The last scans did not match; the pose is a prediction.
  kRelocalised,   ///< The pose was just found again (relocalisation or set_pose); tracking follows.
};

std::string_view ToString(TrackingState state);

/// One estimated robot pose as the pose socket sends it (REP 103/105: x forward, y left, yaw
/// counter-clockwise, metres and radians). `x_m, y_m, yaw_rad` is T_map_base; `T_map_odom` is the
/// correction that takes the odometry frame to the map. Value type.
struct PoseMessage {
  std::uint64_t seq = 0;              ///< Strictly increasing per daemon run, from 1.
  std::int64_t sensor_stamp_ns = 0;   ///< Stamp of the scan the pose belongs to, sensor clock (ns since epoch).
  std::int64_t host_stamp_ns = 0;     ///< Host CLOCK_REALTIME when the pose was estimated (ns since epoch).
  std::string frame_id = "map";       ///< Parent frame.
  std::string odom_frame_id = "odom";
  std::string child_frame_id = "base_link";
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double odom_x_m = 0.0;  ///< T_map_odom (the map correction of the odometry frame).
  double odom_y_m = 0.0;
  double odom_yaw_rad = 0.0;
  /// Covariance of (x, y, yaw), row-major, m² / m·rad / rad².
  std::array<double, 9> covariance{};
  TrackingState state = TrackingState::kInitialising;
  /// Match quality in [0, 1] (1 = every point on the map surface); 0 when nothing was matched.
  double match_score = 0.0;
};

}  // namespace wsdf::daemon
