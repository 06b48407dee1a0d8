#pragma once

#include <sys/socket.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/can_bus_status.h"
#include "drivers/can/can_filter.h"
#include "drivers/can/can_frame.h"

namespace wsdf::can {

/// Options of SocketCanReader::Open.
struct SocketCanOptions {
  /// Interface to bind, e.g. "can0"; "any" binds all CAN interfaces.
  std::string interface = "can0";
  /// Receive filters (at most 512); empty = receive every frame.
  std::vector<CanFilter> filters{};
  /// Enable CAN FD reception (CAN_RAW_FD_FRAMES); classic frames still arrive.
  bool receive_fd_frames = true;
  /// Subscribe to all error frame classes (CAN_RAW_ERR_FILTER) for bus-off / error-passive status.
  bool receive_error_frames = true;
  /// Socket receive buffer, bytes (SO_RCVBUF, capped by net.core.rmem_max); 0 keeps the default.
  int receive_buffer_bytes = 0;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Outcome of SocketCanReader::Read.
enum class CanReadStatus {
  kFrame,     ///< `*frame` holds a frame.
  kTimeout,   ///< Nothing arrived within the timeout.
  kClosed,    ///< The peer closed the socket (socketpair) or the interface went away.
  kRejected,  ///< A datagram arrived that is not a valid frame image (counted, see `*error`).
  kError,     ///< The socket failed (see `*error`).
};

/// Counters of SocketCanReader.
struct SocketCanReaderStats {
  std::uint64_t frames = 0;                ///< Frames returned (data, remote and error frames).
  std::uint64_t fd_frames = 0;             ///< Of which CAN FD.
  std::uint64_t error_frames = 0;          ///< Of which error frames (also fed to the bus status).
  std::uint64_t rejected = 0;              ///< Datagrams of the wrong size or with an invalid length.
  std::uint64_t read_errors = 0;           ///< Failed recvmsg/poll calls.
  std::uint64_t without_kernel_stamp = 0;  ///< Frames stamped from clock_gettime because no cmsg came.
  std::uint32_t kernel_drops = 0;  ///< Latest cumulative SO_RXQ_OVFL count: frames the kernel dropped.
};

/// Reads frames from a CAN_RAW socket — or from any message-preserving socket carrying 16-byte
/// `can_frame` / 72-byte `canfd_frame` images, e.g. a socketpair(AF_UNIX, SOCK_SEQPACKET) in tests —
/// through one recvmsg path that dispatches on the received size, takes the kernel receive timestamp
/// (CLOCK_REALTIME, SO_TIMESTAMPNS) and the drop counter (SO_RXQ_OVFL), and follows the bus state from
/// error frames. Owns its file descriptor. Not thread-safe (one reading thread).
class SocketCanReader {
 public:
  /// Opens, configures and binds a CAN_RAW socket; nullptr with `*error` set on failure (e.g. a kernel
  /// without AF_CAN: "Address family not supported by protocol"). `options` must be valid (asserted).
  static std::unique_ptr<SocketCanReader> Open(const SocketCanOptions& options, std::string* error);

  /// Adopts `fd` (closed by the destructor) and asks it for nanosecond receive timestamps.
  explicit SocketCanReader(int fd);
  ~SocketCanReader();
  SocketCanReader(const SocketCanReader&) = delete;
  SocketCanReader& operator=(const SocketCanReader&) = delete;

  /// Waits up to `timeout_ms` (-1 = forever, 0 = poll) for one frame.
  CanReadStatus Read(CanFrame* frame, int timeout_ms, std::string* error);

  /// Sends one frame (needs interface MTU 72 for FD); false with `*error` on failure.
  bool Write(const CanFrame& frame, std::string* error);

  int fd() const { return fd_; }
  CanBusState bus_state() const { return bus_status_.state(); }
  const CanBusStatusTracker& bus_status() const { return bus_status_; }
  const SocketCanReaderStats& stats() const { return stats_; }

 private:
  CanReadStatus Accept(const std::uint8_t* bytes, std::size_t size, const msghdr& message, CanFrame* frame,
                       std::string* error);

  int fd_;
  CanBusStatusTracker bus_status_;
  SocketCanReaderStats stats_;
};

}  // namespace wsdf::can
