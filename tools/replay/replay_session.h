#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "drivers/can/candump_log_reader.h"
#include "drivers/robosense/pcap_packet_source.h"
#include "tools/replay/can_frame_sender.h"
#include "tools/replay/replay_clock.h"
#include "tools/replay/udp_datagram_sender.h"

namespace wsdf::replay {

/// What a replay sends and how fast.
struct ReplayOptions {
  std::string pcap;     ///< Capture whose UDP datagrams are sent; empty = none.
  std::string candump;  ///< candump log whose frames are sent; empty = none.
  UdpSenderOptions udp;
  std::string can_target;  ///< `unix:PATH` or a SocketCAN interface; needed with `candump`.
  double speed = 1.0;      ///< 1 = real time, N = N times faster, 0 = as fast as possible.
  /// A record sent later than this after its deadline is counted as late.
  std::chrono::nanoseconds late_threshold = std::chrono::milliseconds(5);

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// Counters of a replay.
struct ReplayStats {
  std::uint64_t udp_datagrams = 0;  ///< Datagrams read from the capture.
  std::uint64_t udp_sent = 0;
  std::uint64_t udp_send_errors = 0;
  std::uint64_t pcap_malformed = 0;  ///< Records the capture reader could not parse (skipped).
  std::uint64_t can_frames = 0;      ///< Frames read from the candump log.
  std::uint64_t can_sent = 0;
  std::uint64_t can_send_errors = 0;  ///< E.g. the daemon's CAN socket not bound, or its queue full.
  std::uint64_t candump_errors = 0;   ///< Malformed candump lines (skipped).
  std::uint64_t late_events = 0;      ///< Records sent later than late_threshold after their deadline.
  std::chrono::nanoseconds max_lateness{0};
  double log_seconds = 0.0;   ///< Log time from the first to the last record sent.
  double wall_seconds = 0.0;  ///< Host time the replay took.
  bool stopped = false;       ///< Ended by a stop request before the end of the inputs.
};

/// Replays a RoboSense capture (UDP datagrams to loopback ports) and a candump log (frames to a CAN
/// target) merged in time order on one ReplayClock. The capture is read by PcapPacketSource (its own
/// pacing off: the merged clock paces both streams), the log by CandumpLogReader. Not thread-safe; the stop
/// flag may be set from anywhere (a SIGINT handler).
class ReplaySession {
 public:
  /// Opens inputs and outputs; nullptr with `*error` on invalid options, a missing or malformed input
  /// file, or a socket that cannot be opened.
  static std::unique_ptr<ReplaySession> Open(const ReplayOptions& options, const std::atomic<bool>* stop,
                                             std::string* error);

  /// Sends everything (or until the stop flag). Returns a fatal read error of the capture, else empty.
  /// The first send error is kept in first_send_error(); sending goes on.
  std::string Run();

  const ReplayStats& stats() const { return stats_; }
  const std::string& first_send_error() const { return first_send_error_; }
  const std::string& first_input_error() const;
  /// Meaningful after Run() sent something.
  ReplayTimeMap time_map() const { return clock_.time_map(); }

 private:
  ReplaySession(const ReplayOptions& options, const std::atomic<bool>* stop);
  void StartClock(SensorTime first);
  void Due(SensorTime stamp);
  void SendCanUpTo(std::optional<SensorTime> limit);
  void KeepSendError(bool ok, const std::string& error);
  void Finish(std::chrono::steady_clock::time_point wall_start);

  ReplayOptions options_;
  const std::atomic<bool>* stop_;
  ReplayClock clock_;
  std::unique_ptr<PcapPacketSource> pcap_;
  std::unique_ptr<can::CandumpLogReader> candump_;
  std::optional<can::CandumpRecord> next_can_;
  std::unique_ptr<UdpDatagramSender> udp_;
  std::unique_ptr<CanFrameSender> can_;
  std::optional<SensorTime> first_stamp_, last_stamp_;
  std::string first_send_error_;
  ReplayStats stats_;
};

}  // namespace wsdf::replay
