#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "drivers/can/can_frame.h"
#include "drivers/can/socketcan_reader.h"

namespace wsdf::replay {

/// Counters of CanFrameSender.
struct CanSenderStats {
  std::uint64_t sent = 0;         ///< Frames handed to the kernel.
  std::uint64_t send_errors = 0;  ///< Failed sends (no receiver bound, buffer full, bus down); lost.
};

/// Sends CAN frames to a daemon's CAN input: either a SocketCAN interface (`vcan0`, `can0`: a CAN_RAW
/// write through SocketCanReader) or the daemon's test-only input `unix:PATH`, an AF_UNIX SOCK_DGRAM
/// socket bound at PATH that receives the same 16-byte `struct can_frame` / 72-byte `struct canfd_frame`
/// images as CAN_RAW. A full receive queue of the local socket blocks a send for up to 200 ms (the frame is
/// then lost and counted). Owns its socket. Not thread-safe.
class CanFrameSender {
 public:
  /// Opens the target; nullptr with `*error` when the target is malformed or its socket cannot be opened
  /// (a kernel without AF_CAN says "Address family not supported by protocol").
  static std::unique_ptr<CanFrameSender> Open(const std::string& target, std::string* error);
  ~CanFrameSender();
  CanFrameSender(const CanFrameSender&) = delete;
  CanFrameSender& operator=(const CanFrameSender&) = delete;

  /// Sends one frame; false (counted, `*error` set) on failure.
  bool Send(const can::CanFrame& frame, std::string* error);

  const CanSenderStats& stats() const { return stats_; }

 private:
  CanFrameSender(int unix_fd, std::string unix_path);
  explicit CanFrameSender(std::unique_ptr<can::SocketCanReader> socketcan);

  int unix_fd_ = -1;
  std::string unix_path_;
  std::unique_ptr<can::SocketCanReader> socketcan_;
  CanSenderStats stats_;
};

}  // namespace wsdf::replay
