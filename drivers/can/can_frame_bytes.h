#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "drivers/can/can_frame.h"

namespace wsdf::can {

/// Conversion between CanFrame and the kernel's `struct can_frame` (16 bytes, CAN_MTU) and
/// `struct canfd_frame` (72 bytes, CANFD_MTU) images, in host byte order as read from a CAN_RAW socket.

/// Decodes a 16- or 72-byte image (the size tells classic from FD). Nullopt with `*error` set when the
/// size or the length field is invalid. The stamp is left at zero.
std::optional<CanFrame> CanFrameFromBytes(std::span<const std::uint8_t> bytes, std::string* error);

/// The 16-byte image of a classic frame, or the 72-byte image of an FD frame (`frame.fd`).
/// Precondition: `frame.length` fits the frame type (asserted).
std::vector<std::uint8_t> CanFrameToBytes(const CanFrame& frame);

}  // namespace wsdf::can
