#pragma once

#include <sys/socket.h>

#include <cstring>
#include <optional>

#include "core/common/sensor_time.h"

namespace wsdf {

/// Copies the payload of one control message of a `recvmsg` result into `value`; false (nothing copied)
/// when the payload is shorter than T.
template <typename T>
bool ReadControlPayload(const cmsghdr& header, T* value) {
  if (header.cmsg_len < CMSG_LEN(sizeof(T))) return false;
  std::memcpy(value, CMSG_DATA(&header), sizeof(T));
  return true;
}

/// The kernel's receive time (CLOCK_REALTIME) of a `recvmsg` result: SCM_TIMESTAMPNS, or SCM_TIMESTAMP (µs)
/// when only that came; nullopt when neither is attached (SO_TIMESTAMPNS not enabled) or the payload is
/// short. Unlike a clock read after the call returns, it does not move when the receiving thread was
/// descheduled or busy: packets queued in the socket keep the time they arrived. Thread-safe.
std::optional<SensorTime> ReadKernelReceiveStamp(const msghdr& message);

/// Asks the kernel to attach SCM_TIMESTAMPNS to every datagram or frame received on `fd`. Returns false
/// (errno set) if the socket refuses it.
bool EnableKernelReceiveStamps(int fd);

}  // namespace wsdf
