#include "tools/replay/udp_datagram_sender.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // In Asio's headers, see udp_datagram_sender.h.
#include <boost/asio/buffer.hpp>
#include <boost/system/error_code.hpp>
#pragma GCC diagnostic pop

namespace wsdf::replay {

std::string UdpSenderOptions::Validate() const {
  boost::system::error_code ec;
  const boost::asio::ip::address address = boost::asio::ip::make_address(host, ec);
  if (ec) return "host '" + host + "' is not a numeric IPv4 or IPv6 address";
  if (!address.is_loopback() && !allow_non_loopback) {
    return "host '" + host + "' is not a loopback address (pass --allow-non-loopback for a real network)";
  }
  for (const auto& [from, to] : port_map) {
    if (from == 0 || to == 0) return "port 0 cannot be mapped";
  }
  return {};
}

UdpDatagramSender::UdpDatagramSender(const UdpSenderOptions& options, boost::asio::ip::address address)
    : options_(options), address_(address), socket_(io_) {}

std::unique_ptr<UdpDatagramSender> UdpDatagramSender::Open(const UdpSenderOptions& options,
                                                           std::string* error) {
  if (std::string e = options.Validate(); !e.empty()) {
    *error = e;
    return nullptr;
  }
  const boost::asio::ip::address address = boost::asio::ip::make_address(options.host);
  std::unique_ptr<UdpDatagramSender> sender(new UdpDatagramSender(options, address));
  boost::system::error_code ec;
  sender->socket_.open(address.is_v4() ? boost::asio::ip::udp::v4() : boost::asio::ip::udp::v6(), ec);
  if (ec) {
    *error = "cannot open a UDP socket: " + ec.message();
    return nullptr;
  }
  return sender;
}

bool UdpDatagramSender::Send(std::uint16_t captured_port, std::span<const std::uint8_t> payload,
                             std::string* error) {
  const auto mapped = options_.port_map.find(captured_port);
  const std::uint16_t port = mapped == options_.port_map.end() ? captured_port : mapped->second;
  boost::system::error_code ec;
  socket_.send_to(boost::asio::buffer(payload.data(), payload.size()),
                  boost::asio::ip::udp::endpoint(address_, port), 0, ec);
  if (ec) {
    ++stats_.send_errors;
    *error = "UDP send to port " + std::to_string(port) + ": " + ec.message();
    return false;
  }
  ++stats_.sent;
  return true;
}

}  // namespace wsdf::replay
