#pragma once

#include <cstdint>
#include <functional>
#include <span>

#include "core/common/sensor_time.h"

namespace wsdf {

/// What packet sources deliver: the receive (or capture) time, the UDP destination port and the
/// payload. The payload view is valid only during the call.
using PacketCallback = std::function<void(SensorTime receive_time, std::uint16_t destination_port,
                                          std::span<const std::uint8_t> payload)>;

}  // namespace wsdf
