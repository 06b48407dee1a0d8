#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#pragma GCC diagnostic pop

#include "daemon/config/can_config.h"
#include "drivers/can/can_frame.h"
#include "drivers/can/socketcan_reader.h"

namespace wsdf::runtime {

/// The daemon's CAN input on its io_context. `interface` is either a SocketCAN interface name (`can0`,
/// `vcan0`; opened with SocketCanReader::Open and the CAN configuration's filters) or `unix:PATH`, a
/// TEST-ONLY input for kernels without AF_CAN: an AF_UNIX SOCK_DGRAM socket bound at PATH (a stale file
/// there is removed first) that receives one 16-byte `struct can_frame` or 72-byte `struct canfd_frame`
/// image per datagram, in host byte order exactly as CAN_RAW delivers them. Its frames are read by the
/// same SocketCanReader recvmsg path and stamped on receipt (kernel SO_TIMESTAMPNS, CLOCK_REALTIME).
/// Datagrams of any other size are rejected and counted. Use from the io_context's thread.
class CanInput {
 public:
  using FrameCallback = std::function<void(const can::CanFrame& frame)>;
  /// Called for each rejected datagram or read error, with what was wrong (for rate-limited logging).
  using ErrorCallback = std::function<void(const std::string& error)>;

  /// Opens the input; nullptr with `*error` on failure. `socket` must be valid.
  static std::unique_ptr<CanInput> Open(boost::asio::io_context& io, const can::SocketCanOptions& socket,
                                        FrameCallback on_frame, ErrorCallback on_error, std::string* error);
  ~CanInput();
  CanInput(const CanInput&) = delete;
  CanInput& operator=(const CanInput&) = delete;

  /// Stops reading and closes the socket (and removes the unix: socket file).
  void Stop();

  const can::SocketCanReaderStats& stats() const { return reader_->stats(); }
  can::CanBusState bus_state() const { return reader_->bus_state(); }
  /// "unix:PATH" or the interface name.
  const std::string& name() const { return name_; }

 private:
  CanInput(boost::asio::io_context& io, std::unique_ptr<can::SocketCanReader> reader, std::string name,
           std::string unix_path, FrameCallback on_frame, ErrorCallback on_error);
  void Wait();
  void ReadAvailable();

  std::unique_ptr<can::SocketCanReader> reader_;
  boost::asio::posix::stream_descriptor descriptor_;
  std::string name_;
  std::string unix_path_;
  FrameCallback on_frame_;
  ErrorCallback on_error_;
  bool running_ = true;
};

}  // namespace wsdf::runtime
