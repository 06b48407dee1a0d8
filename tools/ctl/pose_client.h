#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "daemon/server/asio_includes.h"

namespace wsdf::ctl {

/// A client of the daemon's pose socket (docs/PROTOCOL.md) for wsdf-ctl: connects over a Unix socket or
/// TCP, writes request lines and reads reply lines, every step with a timeout. Not thread-safe.
class PoseClient {
 public:
  enum class ReadResult { kLine, kTimeout, kClosed };
  using Timeout = std::optional<std::chrono::milliseconds>;  ///< nullopt waits forever.

  /// Empty on success, else why the connection failed.
  std::string ConnectUnix(const std::string& path, std::chrono::milliseconds timeout);
  /// `host` is a name or an address; every resolved address is tried in turn.
  std::string ConnectTcp(const std::string& host, const std::string& port, std::chrono::milliseconds timeout);
  /// Writes `line` and a '\n'. False on timeout or error.
  bool WriteLine(const std::string& line, std::chrono::milliseconds timeout);
  /// The next line, without its '\n'.
  ReadResult ReadLine(std::string* line, Timeout timeout);

 private:
  /// Runs the io_context until the pending operation sets `*done`, or the timeout; then cancels it.
  bool RunUntil(const bool& done, Timeout timeout);

  boost::asio::io_context io_;
  boost::asio::generic::stream_protocol::socket socket_{io_};
  std::string buffer_;
};

}  // namespace wsdf::ctl
