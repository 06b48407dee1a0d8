#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/can/can_signal.h"

namespace wsdf::can {

/// What a message carries, derived from its signals' targets.
enum class MessageKind {
  kImu,    ///< Only imu.* (and none) targets.
  kWheel,  ///< Only wheel.* (and none) targets.
};

/// One CAN message of the map: the DBC `BO_` line plus the expected period, in YAML form.
struct CanMessageSpec {
  /// Message name (unique in the map).
  std::string name{};
  /// Identifier without flag bits: 11-bit (<= 0x7FF) or, with `extended`, 29-bit.
  std::uint32_t id = 0;
  /// 29-bit identifier.
  bool extended = false;
  /// CAN FD frame (payload up to 64 bytes).
  bool fd = false;
  /// Payload length in bytes the message must have (classic 0..8; FD a valid FD length).
  std::size_t length = 8;
  /// The message is reported as timed out when none arrived for this long, seconds.
  double timeout_s = 0.1;
  /// Signals, each with its target field.
  std::vector<CanSignal> signals{};

  /// Derived from the targets; Validate() ensures it is unambiguous.
  MessageKind Kind() const;

  /// Empty when valid, otherwise what is wrong (prefixed with the message name).
  std::string Validate() const;
};

/// The full mapping from CAN messages to IMU and wheel-odometry fields. Value type; thread-compatible.
struct CanMessageMap {
  /// Messages; (id, extended) pairs and names are unique.
  std::vector<CanMessageSpec> messages{};

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;

  /// The message with this identifier, or nullptr.
  const CanMessageSpec* Find(std::uint32_t id, bool extended) const;
  /// The message with this name, or nullptr.
  const CanMessageSpec* FindByName(const std::string& name) const;
};

}  // namespace wsdf::can
