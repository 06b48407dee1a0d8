#pragma once

#include <cstddef>
#include <string>

namespace wsdf::daemon {

/// Where and how the pose server listens, and the limits it holds every client to. Defaults are the
/// shipped configuration (docs/PROTOCOL.md lists them). Value type.
struct PoseServerOptions {
  /// Unix stream socket path; empty disables the Unix socket. A stale socket file at this path is removed
  /// at start (only if it is a socket nobody listens on).
  std::string unix_socket_path = "/run/wsdf-slamd/pose.sock";
  /// Permission bits of the socket file (octal in the YAML file as a string, e.g. "0660").
  unsigned unix_socket_mode = 0660;
  bool tcp_enabled = true;
  /// Loopback by default; another address only when the configuration says so.
  std::string tcp_bind_address = "127.0.0.1";
  /// 0 picks a free port (tests); PoseServer::tcp_port() tells which.
  int tcp_port = 7447;
  /// Connections beyond this get one ERROR line and are closed.
  int max_clients = 128;
  /// A request line longer than this (without its newline) gets an ERROR and is discarded.
  int max_request_line_bytes = 4096;
  /// Bytes queued for one client beyond what the kernel took; a client over it is stalled and dropped.
  int max_client_buffer_bytes = 256 * 1024;
  /// `subscribe {rate_hz}` is clamped to this; rate 0 (every pose) is not limited.
  double max_subscribe_rate_hz = 100.0;

  /// An empty string when the options are usable, else "key: problem" for the first bad field.
  std::string Validate() const;
};

}  // namespace wsdf::daemon
