#pragma once

#include <cstdint>
#include <optional>

#include "core/common/sensor_time.h"

namespace wsdf::odometry {

/// What one wheel-odometry message reported. Robots split these quantities over messages differently
/// (speeds in one, steering angle in another), so every field is optional; WheelOdometryModel combines them.
/// Value type; thread-compatible.
struct WheelOdometryMeasurement {
  SensorTime stamp{};                       ///< When the message was received (driver stamp) or recorded.
  std::optional<double> left_speed_m_s{};   ///< Left wheel (rear left for Ackermann) ground speed, m/s.
  std::optional<double> right_speed_m_s{};  ///< Right wheel (rear right for Ackermann) ground speed, m/s.
  std::optional<double> speed_m_s{};        ///< Vehicle speed at the rear axle centre, m/s.
  std::optional<double>
      steering_angle_rad{};  ///< Ackermann virtual (bicycle) front wheel angle, rad, left positive.
  std::optional<std::uint64_t>
      left_ticks{};  ///< Raw left encoder counter (wraps at the configured bit width).
  std::optional<std::uint64_t>
      right_ticks{};  ///< Raw right encoder counter (wraps at the configured bit width).
};

}  // namespace wsdf::odometry
