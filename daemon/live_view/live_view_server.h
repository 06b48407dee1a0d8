#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "daemon/live_view/beast_includes.h"
#include "daemon/live_view/live_map.h"
#include "daemon/live_view/live_view_channels.h"
#include "daemon/live_view/live_view_options.h"
#include "daemon/live_view/live_view_session.h"
#include "daemon/server/daemon_service.h"
#include "daemon/server/log_rate_limiter.h"
#include "daemon/server/pose_message.h"

namespace wsdf::daemon {

/// The live view: a Foxglove WebSocket server (foxglove.websocket.v1 / foxglove.sdk.v1, JSON encoding,
/// the channels and services of live_view_channels.h) and the daemon's own page (`GET /`) on one TCP port
/// (docs/PROTOCOL.md, "Live view"). It runs on the caller's io_context through a strand and never waits
/// for a client: every subscription holds only its latest message (LiveViewOutbox).
///
/// Created by Create() and owned by shared_ptr. `service` must outlive it. Publish(), Stop() and
/// CountersJson() may be called from any thread.
class LiveViewServer : public std::enable_shared_from_this<LiveViewServer>, private LiveViewSessionListener {
 public:
  static std::shared_ptr<LiveViewServer> Create(boost::asio::io_context& io, LiveViewOptions options,
                                                DaemonService* service, std::string page_html);
  ~LiveViewServer() override;
  LiveViewServer(const LiveViewServer&) = delete;
  LiveViewServer& operator=(const LiveViewServer&) = delete;

  /// Binds and listens, starts the map and status timers. An error for people, empty on success.
  std::string Start();
  /// Stops accepting and closes every session. Idempotent.
  void Stop();
  /// One processed scan: copied and posted to the strand (never blocks the caller).
  void Publish(const PoseMessage& pose, const LaserScan& scan_base, bool inserted);

  /// The port actually bound (useful with port 0); 0 before Start().
  unsigned short port() const { return bound_port_.load(); }
  /// The counters as a JSON object (updated on every status period), for the daemon's status.
  nlohmann::json CountersJson() const;

 private:
  using Strand = boost::asio::strand<boost::asio::io_context::executor_type>;
  struct Observation {
    PoseMessage pose;
    LaserScan scan_base;
    bool inserted = false;
  };

  LiveViewServer(boost::asio::io_context& io, LiveViewOptions options, DaemonService* service,
                 std::string page_html);

  void AcceptNext();
  void OnObservation(const std::shared_ptr<const Observation>& observation);
  void OnMapTimer();
  void OnStatusTimer();
  void ArmTimer(boost::asio::steady_timer& timer, double period_s, void (LiveViewServer::*handler)());
  bool HasSubscribers(LiveViewChannel channel) const;
  /// Sends `payload` to every subscription of `channel` (part: see LiveViewSession::OfferData).
  void FanOut(LiveViewChannel channel, std::uint32_t part, std::int64_t stamp_ns, std::string payload);
  void SendLatest(LiveViewSession& session, std::uint32_t subscription_id, LiveViewChannel channel);
  /// The messages of `channel` for the latest state, as (part, payload).
  std::vector<std::pair<std::uint32_t, std::string>> Messages(LiveViewChannel channel) const;
  static OutgoingFrame DataFrame(std::uint32_t subscription_id, std::int64_t stamp_ns,
                                 std::shared_ptr<const std::string> payload);

  void OnWebSocketOpen(const std::shared_ptr<LiveViewSession>& session) override;
  void OnTextMessage(const std::shared_ptr<LiveViewSession>& session, std::string_view text) override;
  void OnBinaryMessage(const std::shared_ptr<LiveViewSession>& session,
                       std::span<const std::uint8_t> bytes) override;
  void OnSessionClosed(LiveViewSession* session) override;
  void Subscribe(LiveViewSession& session, const nlohmann::json& message);
  void Unsubscribe(LiveViewSession& session, const nlohmann::json& message);
  void CallService(const std::shared_ptr<LiveViewSession>& session, std::uint32_t service_id,
                   std::uint32_t call_id, const nlohmann::json& request);
  ReplyCallback ReplyTo(const std::shared_ptr<LiveViewSession>& session, std::uint32_t service_id,
                        std::uint32_t call_id);
  void BadMessage(LiveViewSession& session, const std::string& problem);

  LiveViewOptions options_;
  DaemonService* service_;
  std::shared_ptr<const std::string> page_;
  Strand strand_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer map_timer_;
  boost::asio::steady_timer status_timer_;
  std::atomic<unsigned short> bound_port_{0};
  std::atomic<bool> stopped_{false};
  std::unordered_map<LiveViewSession*, std::shared_ptr<LiveViewSession>> sessions_;
  LiveViewCounters counters_;
  LogRateLimiter bad_message_log_;
  LogRateLimiter refused_log_;
  // Latest state (strand only).
  std::shared_ptr<const Observation> latest_;
  LiveMap map_;
  std::string map_json_;
  std::int64_t map_stamp_ns_ = 0;
  std::vector<Pose2D> trajectory_;
  bool trajectory_changed_ = false;
  std::string status_json_;
  // CountersJson() snapshot.
  mutable std::mutex counters_mutex_;
  nlohmann::json counters_json_ = nlohmann::json::object();
};

}  // namespace wsdf::daemon
