#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/odometry/imu_measurement.h"
#include "core/odometry/wheel_odometry_measurement.h"
#include "drivers/can/can_frame.h"
#include "drivers/can/can_message_map.h"

namespace wsdf::can {

/// What CanMessageEncoder does with a finite value beyond the range of its signal.
enum class OutOfRangePolicy {
  kReject,    ///< Encode fails: the value does not fit the signal.
  kSaturate,  ///< The nearest representable value is sent, as a sensor clips at the end of its range.
};

/// The inverse of CanMessageDecoder: builds the frame of a mapped message from a typed measurement through
/// the same signal definitions (SI → unit → raw, rounded to the nearest count), so recordings can be
/// synthesised. Signals targeting `none` and bits no signal covers are written as 0; tick counters wrap
/// modulo 2^length. The frame gets the measurement's stamp. Thread-compatible (const after construction).
class CanMessageEncoder {
 public:
  /// `map` must be valid (asserted).
  explicit CanMessageEncoder(CanMessageMap map, OutOfRangePolicy out_of_range = OutOfRangePolicy::kReject);

  /// Frame of IMU message `message_name`; nullopt with `*error` when the message is unknown or not an IMU
  /// message, the measurement lacks a mapped field or has a non-finite value, or (policy kReject) a value
  /// does not fit its signal. With kSaturate the name of every clipped signal is appended to `*saturated`
  /// when it is given.
  std::optional<CanFrame> Encode(const std::string& message_name, const odometry::ImuMeasurement& imu,
                                 std::string* error, std::vector<std::string>* saturated = nullptr) const;

  /// Frame of wheel message `message_name`; errors and saturation as for the IMU overload.
  std::optional<CanFrame> Encode(const std::string& message_name,
                                 const odometry::WheelOdometryMeasurement& wheel, std::string* error,
                                 std::vector<std::string>* saturated = nullptr) const;

  const CanMessageMap& map() const { return map_; }

 private:
  const CanMessageSpec* FindMessage(const std::string& name, MessageKind kind, std::string* error) const;
  std::optional<std::uint64_t> RawFromSi(const CanSignal& signal, std::optional<double> value_si,
                                         std::string* error, std::vector<std::string>* saturated) const;

  CanMessageMap map_;
  OutOfRangePolicy out_of_range_;
};

}  // namespace wsdf::can
