#pragma once

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include <nlohmann/json.hpp>
#include "daemon/server/asio_includes.h"

#include "daemon/server/daemon_service.h"
#include "daemon/server/log_rate_limiter.h"
#include "daemon/server/pose_message.h"
#include "daemon/server/pose_request_handler.h"
#include "daemon/server/pose_server_counters.h"
#include "daemon/server/pose_server_options.h"
#include "daemon/server/pose_session.h"
#include "daemon/server/pose_session_listener.h"

namespace wsdf::daemon {

/// The pose socket: newline-delimited JSON on a Unix socket and on TCP (docs/PROTOCOL.md). Sends a VERSION
/// banner on connect, answers requests through a DaemonService, and streams poses to subscribers. It runs
/// on the caller's io_context (through a strand, so the context may have several threads) and never waits
/// for a client: each has a bounded write buffer and is dropped when it overflows.
///
/// Created by Create() and owned by shared_ptr (handlers keep it alive). `service` must outlive it.
/// PublishPose(), Stop() and the counters may be called from any thread.
class PoseServer : public std::enable_shared_from_this<PoseServer>, private PoseSessionListener {
 public:
  static std::shared_ptr<PoseServer> Create(boost::asio::io_context& io, PoseServerOptions options,
                                            DaemonService* service);
  ~PoseServer() override;
  PoseServer(const PoseServer&) = delete;
  PoseServer& operator=(const PoseServer&) = delete;

  /// Opens the sockets (removing a stale Unix socket file; refusing a path that is not a socket or that
  /// another process listens on) and starts accepting. Returns an error for people, empty on success.
  /// Call once, before or while the io_context runs.
  std::string Start();
  /// Stops accepting, closes every session and removes the socket file. Idempotent.
  void Stop();

  /// Hands one pose to the subscribers. Never blocks: one post to the server's strand, where the pose is
  /// serialised once and queued to every subscriber (rate limits and buffer limits applied there).
  void PublishPose(const PoseMessage& pose);

  /// The TCP port actually bound (useful with tcp_port 0); 0 when TCP is off or not started.
  unsigned short tcp_port() const { return bound_tcp_port_; }
  const PoseServerOptions& options() const { return options_; }
  PoseServerCounters::Values Counters() const { return counters_->Snapshot(); }
  /// The counters as a JSON object, for the daemon's status.
  nlohmann::json CountersJson() const { return counters_->ToJson(); }

 private:
  using Strand = boost::asio::strand<boost::asio::io_context::executor_type>;

  PoseServer(boost::asio::io_context& io, PoseServerOptions options, DaemonService* service);

  std::string OpenUnixSocket();
  std::string OpenTcpSocket();
  template <typename Acceptor>
  void AcceptNext(Acceptor& acceptor, bool is_tcp);
  void OnAccepted(std::shared_ptr<PoseSession::Socket> socket, bool is_tcp);
  void Reject(std::shared_ptr<PoseSession::Socket> socket);
  void FanOut(const PoseMessage& pose);
  void CloseAll();
  void RemoveSocketFile();

  void OnRequestLine(const std::shared_ptr<PoseSession>& session, std::string_view line) override;
  void OnLineTooLong(const std::shared_ptr<PoseSession>& session) override;
  void OnSessionClosed(PoseSession* session) override;

  PoseServerOptions options_;
  DaemonService* service_;
  Strand strand_;
  std::shared_ptr<PoseServerCounters> counters_;
  PoseRequestHandler handler_;
  boost::asio::local::stream_protocol::acceptor unix_acceptor_;
  boost::asio::ip::tcp::acceptor tcp_acceptor_;
  boost::asio::steady_timer accept_retry_timer_;
  unsigned short bound_tcp_port_ = 0;
  bool socket_file_created_ = false;
  std::atomic<bool> stopped_{false};
  std::unordered_map<PoseSession*, std::shared_ptr<PoseSession>> sessions_;
  std::size_t open_sessions_ = 0;
  // Errors from clients are logged at most once per 10 s per kind, with the count of those not logged.
  LogRateLimiter rejected_log_;
  LogRateLimiter dropped_log_;
  LogRateLimiter bad_request_log_;
};

}  // namespace wsdf::daemon
