#pragma once

#include <chrono>

#include "drivers/can/can_frame.h"
#include "drivers/robosense/lidar_frame.h"

namespace wsdf::runtime {

/// One item of the sensor queue (io thread → front-end thread): a LiDAR frame or a CAN frame, in arrival
/// order. Slots are reused, so moving a frame in and out does not allocate beyond the driver's own.
struct SensorEvent {
  enum class Kind { kLidar, kCan };
  Kind kind = Kind::kLidar;
  LidarFrame lidar;   ///< kLidar.
  can::CanFrame can;  ///< kCan.
  /// kLidar: when the datagram that completed the frame was received (the latency's start).
  std::chrono::steady_clock::time_point completed_at{};
  /// kLidar: when the front-end thread took it from the queue (the latency breakdown: queue vs wait).
  std::chrono::steady_clock::time_point popped_at{};
};

}  // namespace wsdf::runtime
