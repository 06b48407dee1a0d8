#pragma once

#include <string>

#include "core/odometry/odometry_integrator.h"
#include "core/odometry/wheel_odometry_model.h"
#include "drivers/can/can_message_map.h"
#include "drivers/can/socketcan_reader.h"

namespace wsdf {

/// Everything the daemon needs to read IMU and wheel odometry from CAN: the socket, the message map and the
/// odometry models, as loaded from a YAML file such as config/can/example.yaml. Value type.
struct CanConfig {
  /// SocketCAN interface and socket options.
  can::SocketCanOptions socket;
  /// Install one exact-match receive filter per mapped message (in addition to socket.filters).
  bool filter_mapped_ids = true;
  /// Mapping of CAN messages to IMU and wheel-odometry fields.
  can::CanMessageMap map;
  /// Kinematics, tick counters and steering handling.
  odometry::WheelOdometryModelOptions wheel_odometry;
  /// Fusion of wheel speed and IMU yaw rate.
  odometry::OdometryIntegratorOptions integrator;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;

  /// The socket options with the mapped-id filters added when filter_mapped_ids is set.
  can::SocketCanOptions EffectiveSocketOptions() const;
};

}  // namespace wsdf
