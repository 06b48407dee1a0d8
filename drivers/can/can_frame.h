#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/common/sensor_time.h"

namespace wsdf::can {

/// One CAN or CAN FD frame as received or logged, independent of the socket structures.
/// For an error frame (`error`), `id` holds the error class bits (CAN_ERR_* of <linux/can/error.h>) and
/// `data` the 8 error detail bytes. Value type; thread-compatible.
struct CanFrame {
  static constexpr std::size_t kMaxClassicLength = 8;
  static constexpr std::size_t kMaxFdLength = 64;
  static constexpr std::uint32_t kStandardIdMask = 0x7FF;       ///< 11-bit identifier.
  static constexpr std::uint32_t kExtendedIdMask = 0x1FFFFFFF;  ///< 29-bit identifier.
  static constexpr std::uint8_t kFdBitRateSwitch = 0x01;        ///< CANFD_BRS.
  static constexpr std::uint8_t kFdErrorStateIndicator = 0x02;  ///< CANFD_ESI.

  std::uint32_t id = 0;       ///< Identifier without flag bits (11 or 29 bits), or error class for errors.
  bool extended = false;      ///< 29-bit identifier (CAN_EFF_FLAG).
  bool remote = false;        ///< Remote transmission request (CAN_RTR_FLAG); classic CAN only.
  bool error = false;         ///< Error frame (CAN_ERR_FLAG).
  bool fd = false;            ///< CAN FD frame (read as a 72-byte canfd_frame).
  std::uint8_t fd_flags = 0;  ///< CAN FD flags (BRS, ESI); 0 for classic frames.
  std::uint8_t length = 0;    ///< Payload bytes: 0..8 classic (RTR: requested length), 0..64 FD.
  std::uint8_t len8_dlc = 0;  ///< Classic DLC 9..15 carried with an 8-byte payload, else 0.
  std::array<std::uint8_t, kMaxFdLength> data{};  ///< Payload; bytes past `length` are zero.
  SensorTime stamp{};  ///< Receive time (kernel CLOCK_REALTIME stamp, or the log's timestamp).
};

/// True when `length` is a valid CAN FD payload length (0..8, 12, 16, 20, 24, 32, 48, 64).
constexpr bool IsValidFdLength(std::size_t length) {
  return length <= 8 || length == 12 || length == 16 || length == 20 || length == 24 || length == 32 ||
         length == 48 || length == 64;
}

}  // namespace wsdf::can
