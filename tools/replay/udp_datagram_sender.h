#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // GCC 12 flags Asio's own scheduler code.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#pragma GCC diagnostic pop

namespace wsdf::replay {

/// Options of UdpDatagramSender.
struct UdpSenderOptions {
  /// Destination address. Loopback (127.0.0.0/8, ::1) unless allow_non_loopback.
  std::string host = "127.0.0.1";
  /// Destination port per captured destination port (e.g. 6699 → 16699); ports not in the map are kept.
  std::map<std::uint16_t, std::uint16_t> port_map;
  /// Permits a non-loopback destination (a real robot's network; never used by the tests).
  bool allow_non_loopback = false;

  /// Empty when valid (a numeric IPv4/IPv6 address, loopback unless allowed), otherwise what is wrong.
  std::string Validate() const;
};

/// Counters of UdpDatagramSender.
struct UdpSenderStats {
  std::uint64_t sent = 0;         ///< Datagrams handed to the kernel.
  std::uint64_t send_errors = 0;  ///< Failed sends (e.g. ENOBUFS); the datagram is lost.
};

/// Sends UDP datagrams to one host through a Boost.Asio socket (synchronous send_to), mapping captured
/// destination ports to the receiver's. Not thread-safe.
class UdpDatagramSender {
 public:
  /// Opens the socket; nullptr with `*error` for invalid options or a socket failure.
  static std::unique_ptr<UdpDatagramSender> Open(const UdpSenderOptions& options, std::string* error);

  /// Sends `payload` to the port `captured_port` maps to; false (counted, `*error` set) on failure.
  bool Send(std::uint16_t captured_port, std::span<const std::uint8_t> payload, std::string* error);

  const UdpSenderStats& stats() const { return stats_; }

 private:
  UdpDatagramSender(const UdpSenderOptions& options, boost::asio::ip::address address);

  UdpSenderOptions options_;
  boost::asio::ip::address address_;
  boost::asio::io_context io_;
  boost::asio::ip::udp::socket socket_;
  UdpSenderStats stats_;
};

}  // namespace wsdf::replay
