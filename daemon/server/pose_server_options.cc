#include "daemon/server/pose_server_options.h"

#include <cmath>

#include "daemon/server/asio_includes.h"

namespace wsdf::daemon {

std::string PoseServerOptions::Validate() const {
  constexpr std::size_t kMaxUnixPathBytes = 107;  // sizeof(sockaddr_un::sun_path) - 1 on Linux.
  if (unix_socket_path.empty() && !tcp_enabled) {
    return "unix_socket_path: empty and tcp_enabled is false, the server would not listen anywhere";
  }
  if (unix_socket_path.size() > kMaxUnixPathBytes) return "unix_socket_path: longer than 107 bytes";
  if (!unix_socket_path.empty() && unix_socket_path.find('\0') != std::string::npos) {
    return "unix_socket_path: contains a NUL byte";
  }
  if (unix_socket_mode > 0777) return "unix_socket_mode: expected permission bits 0000..0777";
  if ((unix_socket_mode & 0600) != 0600) {
    return "unix_socket_mode: the owner needs read and write (0600) to run the socket";
  }
  if (tcp_enabled) {
    boost::system::error_code error;
    boost::asio::ip::make_address(tcp_bind_address, error);
    if (error) return "tcp_bind_address: '" + tcp_bind_address + "' is not an IPv4 or IPv6 address";
  }
  if (tcp_port < 0 || tcp_port > 65535) return "tcp_port: expected 0..65535 (0 = any free port)";
  if (max_clients < 1 || max_clients > 4096) return "max_clients: expected 1..4096";
  if (max_request_line_bytes < 64 || max_request_line_bytes > 1024 * 1024) {
    return "max_request_line_bytes: expected 64..1048576";
  }
  if (max_client_buffer_bytes < 4096 || max_client_buffer_bytes > 64 * 1024 * 1024) {
    return "max_client_buffer_bytes: expected 4096..67108864";
  }
  if (!std::isfinite(max_subscribe_rate_hz) || max_subscribe_rate_hz <= 0.0 ||
      max_subscribe_rate_hz > 10000.0) {
    return "max_subscribe_rate_hz: expected > 0 and <= 10000";
  }
  return {};
}

}  // namespace wsdf::daemon
