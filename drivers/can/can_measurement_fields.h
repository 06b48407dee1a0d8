#pragma once

#include <cstdint>
#include <optional>

#include "core/odometry/imu_measurement.h"
#include "core/odometry/wheel_odometry_measurement.h"
#include "drivers/can/can_signal.h"

namespace wsdf::can {

/// Reads and writes the measurement field named by a SignalTarget, in SI units, so the decoder and the
/// encoder share one mapping. Setting an IMU axis creates its group with the other axes NaN.
/// Functions of values; thread-safe.

/// Sets the IMU field of `target` (an imu.* target; others are ignored).
void SetImuField(SignalTarget target, double value_si, odometry::ImuMeasurement* imu);
/// The IMU field of `target`; nullopt when absent or NaN.
std::optional<double> GetImuField(const odometry::ImuMeasurement& imu, SignalTarget target);

/// Sets a wheel speed/steering field of `target` (tick targets are set with SetWheelTicks).
void SetWheelField(SignalTarget target, double value_si, odometry::WheelOdometryMeasurement* wheel);
/// A wheel speed/steering field; nullopt when absent.
std::optional<double> GetWheelField(const odometry::WheelOdometryMeasurement& wheel, SignalTarget target);

/// Sets a tick counter field (wheel.left_ticks / wheel.right_ticks).
void SetWheelTicks(SignalTarget target, std::uint64_t ticks, odometry::WheelOdometryMeasurement* wheel);
/// A tick counter field; nullopt when absent.
std::optional<std::uint64_t> GetWheelTicks(const odometry::WheelOdometryMeasurement& wheel,
                                           SignalTarget target);

}  // namespace wsdf::can
