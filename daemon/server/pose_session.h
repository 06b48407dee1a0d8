#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "daemon/server/asio_includes.h"

#include "daemon/server/pose_server_counters.h"
#include "daemon/server/pose_session_listener.h"

namespace wsdf::daemon {

/// One client connection of the pose server (Unix or TCP): splits what it reads into request lines,
/// queues what it must write in a bounded buffer, and holds the client's pose subscription (rate-limited,
/// latest pose wins). A client whose queued bytes would exceed the limit is dropped: the daemon never waits
/// for a client. Every member runs on the socket's executor (the server's strand). Owned by shared_ptr.
class PoseSession : public std::enable_shared_from_this<PoseSession> {
 public:
  using Socket = boost::asio::generic::stream_protocol::socket;
  using Line = std::shared_ptr<const std::string>;

  struct Limits {
    std::size_t max_request_line_bytes = 4096;
    std::size_t max_buffer_bytes = 256 * 1024;
  };

  PoseSession(Socket socket, Limits limits, std::weak_ptr<PoseSessionListener> listener,
              std::shared_ptr<PoseServerCounters> counters);

  /// Starts reading requests.
  void Start();
  /// Queues one protocol line ('\n'-terminated); drops the client if its buffer would overflow.
  void Send(Line line);
  void Send(std::string line) { Send(std::make_shared<const std::string>(std::move(line))); }
  /// Every pose from now on (rate_hz = 0), or at most rate_hz poses per second, the latest winning.
  void Subscribe(double rate_hz);
  void Unsubscribe();
  /// A pose line for the subscription, if any; sent now, or later when the rate allows.
  void OfferPose(const Line& pose_line);
  /// Closes the socket; pending handlers finish quietly. Tells the listener once.
  void Close();

  bool closed() const { return closed_; }
  /// True when the session was closed because its write buffer overflowed.
  bool dropped_slow() const { return dropped_slow_; }
  bool subscribed() const { return subscribed_; }

 private:
  void ReadSome();
  void ConsumeBytes(std::size_t count);
  /// Writes as much of the queue as the kernel takes now (non-blocking); waits for the socket to be
  /// writable again if some is left.
  void Flush();
  void ConsumeWritten(std::size_t bytes);
  void SendSubscribed(Line line);
  void ArmRateTimer();

  Socket socket_;
  Limits limits_;
  std::weak_ptr<PoseSessionListener> listener_;
  std::shared_ptr<PoseServerCounters> counters_;

  std::array<char, 4096> read_buffer_{};
  std::string partial_line_;
  bool discarding_line_ = false;

  std::deque<Line> queued_;         ///< What the kernel has not taken yet.
  std::size_t front_offset_ = 0;    ///< Bytes of queued_.front() already written.
  std::size_t buffered_bytes_ = 0;  ///< Unwritten bytes in queued_.
  bool waiting_writable_ = false;
  std::vector<boost::asio::const_buffer> write_buffers_;
  bool closed_ = false;
  bool dropped_slow_ = false;

  bool subscribed_ = false;
  std::chrono::steady_clock::duration min_interval_{};
  std::chrono::steady_clock::time_point last_pose_sent_{};
  Line pending_pose_;
  boost::asio::steady_timer rate_timer_;
  bool rate_timer_armed_ = false;
};

}  // namespace wsdf::daemon
