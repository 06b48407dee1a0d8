#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

// GCC reports -Wnull-dereference inside Asio's own scheduler code once it is inlined here; the
// suppression is limited to the Asio headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>
#pragma GCC diagnostic pop

#include "drivers/robosense/packet_callback.h"

namespace wsdf {

/// Options of UdpPacketSource.
struct UdpSourceOptions {
  /// Local address to bind, e.g. "0.0.0.0" (all interfaces) or "127.0.0.1".
  std::string bind_address = "0.0.0.0";
  /// UDP ports to receive on (MSOP then DIFOP for a RoboSense); 0 = an ephemeral port (tests).
  std::vector<std::uint16_t> ports{6699, 7788};
  /// SO_RCVBUF request, bytes; 0 = leave the OS default. The kernel caps it at net.core.rmem_max.
  int receive_buffer_bytes = 4 * 1024 * 1024;
  /// Optional IPv4 multicast group to join on every port (empty = unicast/broadcast only).
  std::string multicast_group;
  /// If no datagram arrives on the first port for this long, the status becomes kTimeout, seconds.
  double data_timeout_s = 1.0;

  std::string Validate() const;
};

/// Liveness of the data stream, reported on every change.
enum class UdpSourceStatus { kReceiving, kTimeout };

/// Counters of UdpPacketSource; readable from any thread.
struct UdpSourceStats {
  std::atomic<std::uint64_t> datagrams{0};  ///< Delivered to the callback.
  std::atomic<std::uint64_t> bytes{0};
  std::atomic<std::uint64_t> receive_errors{0};  ///< Failed receive calls (socket errors).
  std::atomic<std::uint64_t> timeouts{0};        ///< Transitions into kTimeout.
  /// Datagrams without a kernel receive time (SO_TIMESTAMPNS refused): stamped when read instead.
  std::atomic<std::uint64_t> host_stamped{0};
};

/// Receives UDP datagrams with Boost.Asio on one socket per port and hands them, stamped with the
/// kernel's receive time (SO_TIMESTAMPNS, CLOCK_REALTIME; the host clock when read where the kernel gives
/// none), to a callback. Callbacks run on the thread(s) running the
/// io_context: run it on one thread if the consumer (e.g. RoboSenseDriver) is not thread-safe.
/// Start()/Stop() must be called from the io_context's thread or before/after it runs.
class UdpPacketSource {
 public:
  using StatusCallback = std::function<void(UdpSourceStatus status)>;

  UdpPacketSource(boost::asio::io_context& io, const UdpSourceOptions& options, PacketCallback on_packet,
                  StatusCallback on_status = nullptr);
  ~UdpPacketSource();
  UdpPacketSource(const UdpPacketSource&) = delete;
  UdpPacketSource& operator=(const UdpPacketSource&) = delete;

  /// Opens, configures and binds the sockets and starts receiving. Returns an error message, empty on
  /// success (e.g. "address in use"). Precondition: options.Validate() is empty.
  std::string Start();
  /// Closes the sockets and the timer; pending handlers complete with operation_aborted.
  void Stop();

  /// Port actually bound for options.ports[index] (resolves ephemeral ports). 0 before Start().
  std::uint16_t bound_port(std::size_t index) const;
  /// SO_RCVBUF the kernel granted on the first socket, bytes (Linux reports twice the request).
  int granted_receive_buffer_bytes() const { return granted_receive_buffer_bytes_; }
  const UdpSourceStats& stats() const { return stats_; }

 private:
  struct Channel {
    explicit Channel(boost::asio::io_context& io) : socket(io) {}
    boost::asio::ip::udp::socket socket;
    std::array<std::uint8_t, 65536> buffer{};
    std::uint16_t port = 0;
  };

  std::string OpenChannel(std::uint16_t port, Channel* channel);
  void Receive(Channel* channel, bool is_data_channel);
  /// Reads one queued datagram (non-blocking) and delivers it; false when none is queued or on an error.
  bool ReceiveQueued(Channel* channel, bool is_data_channel);
  void ArmTimer();
  void SetStatus(UdpSourceStatus status);

  boost::asio::io_context& io_;
  UdpSourceOptions options_;
  PacketCallback on_packet_;
  StatusCallback on_status_;
  std::vector<std::unique_ptr<Channel>> channels_;
  boost::asio::steady_timer timer_;
  std::chrono::steady_clock::time_point last_data_{};
  UdpSourceStatus status_ = UdpSourceStatus::kReceiving;
  int granted_receive_buffer_bytes_ = 0;
  bool running_ = false;
  UdpSourceStats stats_;
};

}  // namespace wsdf
