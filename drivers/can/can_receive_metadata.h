#pragma once

#include <sys/socket.h>

#include <cstdint>
#include <optional>

#include "core/common/sensor_time.h"

namespace wsdf::can {

/// What the kernel attached to a received frame as control messages.
struct CanReceiveMetadata {
  /// Kernel receive time (CLOCK_REALTIME) from SCM_TIMESTAMPNS, or SCM_TIMESTAMP (µs) when only that came.
  std::optional<SensorTime> stamp;
  /// Cumulative count of frames the socket dropped because its receive queue was full (SO_RXQ_OVFL).
  std::optional<std::uint32_t> drop_count;
  /// The frame was sent by this host (MSG_DONTROUTE in msg_flags; candump's " T").
  bool local_origin = false;
};

/// Reads the timestamp and drop-counter control messages of a `recvmsg` result. Unknown control messages
/// and ones with a short payload are ignored. Thread-safe.
CanReceiveMetadata ParseCanReceiveMetadata(const msghdr& message);

}  // namespace wsdf::can
