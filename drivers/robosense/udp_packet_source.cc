#include "drivers/robosense/udp_packet_source.h"

#include <sys/socket.h>
#include <sys/uio.h>

#include <cerrno>
#include <cmath>
#include <ctime>
#include <optional>
#include <utility>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // In Asio's headers, see udp_packet_source.h.
#include <boost/asio/ip/address.hpp>
#include <boost/asio/ip/multicast.hpp>
#pragma GCC diagnostic pop

#include "drivers/socket/kernel_receive_stamp.h"

namespace wsdf {
namespace asio = boost::asio;
using asio::ip::udp;

namespace {
/// Datagrams read per wake-up of one socket before the other sockets get their turn.
constexpr int kMaxDatagramsPerWake = 64;
}  // namespace

std::string UdpSourceOptions::Validate() const {
  boost::system::error_code error;
  asio::ip::make_address(bind_address, error);
  if (error) return "bind_address is not an IP address: " + bind_address;
  if (ports.empty()) return "ports must not be empty";
  if (receive_buffer_bytes < 0) return "receive_buffer_bytes must be >= 0";
  if (!multicast_group.empty()) {
    const auto group = asio::ip::make_address(multicast_group, error);
    if (error || !group.is_v4() || !group.is_multicast())
      return "multicast_group must be an IPv4 multicast address";
  }
  if (!(data_timeout_s > 0.0) || !std::isfinite(data_timeout_s)) return "data_timeout_s must be > 0";
  return {};
}

UdpPacketSource::UdpPacketSource(asio::io_context& io, const UdpSourceOptions& options,
                                 PacketCallback on_packet, StatusCallback on_status)
    : io_(io),
      options_(options),
      on_packet_(std::move(on_packet)),
      on_status_(std::move(on_status)),
      timer_(io) {}

UdpPacketSource::~UdpPacketSource() { Stop(); }

std::string UdpPacketSource::OpenChannel(std::uint16_t port, Channel* channel) {
  boost::system::error_code error;
  const auto address = asio::ip::make_address(options_.bind_address, error);
  const udp::endpoint endpoint(address, port);
  channel->socket.open(endpoint.protocol(), error);
  if (!error) channel->socket.set_option(asio::socket_base::reuse_address(true), error);
  if (!error && options_.receive_buffer_bytes > 0) {
    channel->socket.set_option(asio::socket_base::receive_buffer_size(options_.receive_buffer_bytes), error);
  }
  if (!error) channel->socket.bind(endpoint, error);
  // Best effort: without it datagrams are stamped when read (counted in stats().host_stamped).
  if (!error) (void)EnableKernelReceiveStamps(channel->socket.native_handle());
  if (!error && !options_.multicast_group.empty()) {
    channel->socket.set_option(
        asio::ip::multicast::join_group(asio::ip::make_address_v4(options_.multicast_group)), error);
  }
  if (error) return "UDP port " + std::to_string(port) + ": " + error.message();
  channel->port = channel->socket.local_endpoint(error).port();
  return {};
}

std::string UdpPacketSource::Start() {
  for (std::uint16_t port : options_.ports) {
    auto channel = std::make_unique<Channel>(io_);
    if (std::string error = OpenChannel(port, channel.get()); !error.empty()) {
      Stop();
      return error;
    }
    channels_.push_back(std::move(channel));
  }
  asio::socket_base::receive_buffer_size granted;
  boost::system::error_code ignored;
  channels_.front()->socket.get_option(granted, ignored);
  granted_receive_buffer_bytes_ = granted.value();
  running_ = true;
  last_data_ = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < channels_.size(); ++i) Receive(channels_[i].get(), i == 0);
  ArmTimer();
  return {};
}

void UdpPacketSource::Stop() {
  running_ = false;
  timer_.cancel();
  for (auto& channel : channels_) {
    boost::system::error_code ignored;
    channel->socket.close(ignored);
  }
}

std::uint16_t UdpPacketSource::bound_port(std::size_t index) const {
  return index < channels_.size() ? channels_[index]->port : 0;
}

void UdpPacketSource::Receive(Channel* channel, bool is_data_channel) {
  channel->socket.async_wait(udp::socket::wait_read,
                             [this, channel, is_data_channel](const boost::system::error_code& error) {
                               if (error == asio::error::operation_aborted || !running_) return;
                               if (error) {
                                 ++stats_.receive_errors;
                               } else {
                                 // What is queued, in order; bounded so that a flooded port cannot starve the
                                 // other one.
                                 for (int i = 0; i < kMaxDatagramsPerWake && running_; ++i) {
                                   if (!ReceiveQueued(channel, is_data_channel)) break;
                                 }
                               }
                               if (running_) Receive(channel, is_data_channel);
                             });
}

bool UdpPacketSource::ReceiveQueued(Channel* channel, bool is_data_channel) {
  iovec data{channel->buffer.data(), channel->buffer.size()};
  alignas(cmsghdr) std::array<std::uint8_t, CMSG_SPACE(sizeof(timespec)) + 64> control{};
  msghdr message{};
  message.msg_iov = &data;
  message.msg_iovlen = 1;
  message.msg_control = control.data();
  message.msg_controllen = control.size();
  const ssize_t bytes = ::recvmsg(channel->socket.native_handle(), &message, MSG_DONTWAIT);
  if (bytes < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++stats_.receive_errors;
    return false;
  }
  // The kernel's receive time: a datagram that waited in the socket while this thread was busy or
  // descheduled keeps the time it arrived (the LiDAR clock fit and host-stamped frames depend on it).
  std::optional<SensorTime> stamp = ReadKernelReceiveStamp(message);
  if (!stamp) {
    ++stats_.host_stamped;
    stamp = SensorTime(
        std::chrono::duration_cast<SensorDuration>(std::chrono::system_clock::now().time_since_epoch()));
  }
  ++stats_.datagrams;
  stats_.bytes += static_cast<std::uint64_t>(bytes);
  if (is_data_channel) {
    last_data_ = std::chrono::steady_clock::now();
    SetStatus(UdpSourceStatus::kReceiving);
  }
  on_packet_(*stamp, channel->port,
             std::span<const std::uint8_t>(channel->buffer.data(), static_cast<std::size_t>(bytes)));
  return true;
}

void UdpPacketSource::ArmTimer() {
  const auto timeout = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options_.data_timeout_s));
  timer_.expires_at(last_data_ + timeout);
  timer_.async_wait([this, timeout](const boost::system::error_code& error) {
    if (error || !running_) return;
    if (std::chrono::steady_clock::now() >= last_data_ + timeout) {
      SetStatus(UdpSourceStatus::kTimeout);
      last_data_ = std::chrono::steady_clock::now();  // Re-check one timeout later.
    }
    ArmTimer();
  });
}

void UdpPacketSource::SetStatus(UdpSourceStatus status) {
  if (status == status_ && status == UdpSourceStatus::kReceiving) return;
  if (status == UdpSourceStatus::kTimeout && status_ != UdpSourceStatus::kTimeout) ++stats_.timeouts;
  const bool changed = status != status_;
  status_ = status;
  if (changed && on_status_) on_status_(status);
}

}  // namespace wsdf
