#pragma once

#include <optional>
#include <string>

#include "core/odometry/imu_measurement.h"
#include "core/odometry/wheel_odometry_measurement.h"
#include "drivers/can/can_frame.h"
#include "drivers/can/can_message_map.h"

namespace wsdf::can {

/// The inverse of CanMessageDecoder: builds the frame of a mapped message from a typed measurement through
/// the same signal definitions (SI → unit → raw, rounded to the nearest count), so recordings can be
/// synthesised. Signals targeting `none` and bits no signal covers are written as 0; tick counters wrap
/// modulo 2^length. The frame gets the measurement's stamp. Thread-compatible (const after construction).
class CanMessageEncoder {
 public:
  /// `map` must be valid (asserted).
  explicit CanMessageEncoder(CanMessageMap map);

  /// Frame of IMU message `message_name`; nullopt with `*error` when the message is unknown or not an IMU
  /// message, the measurement lacks a mapped field, or a value does not fit its signal.
  std::optional<CanFrame> Encode(const std::string& message_name, const odometry::ImuMeasurement& imu,
                                 std::string* error) const;

  /// Frame of wheel message `message_name`; errors as for the IMU overload.
  std::optional<CanFrame> Encode(const std::string& message_name,
                                 const odometry::WheelOdometryMeasurement& wheel, std::string* error) const;

  const CanMessageMap& map() const { return map_; }

 private:
  const CanMessageSpec* FindMessage(const std::string& name, MessageKind kind, std::string* error) const;

  CanMessageMap map_;
};

}  // namespace wsdf::can
