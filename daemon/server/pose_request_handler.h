#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include "daemon/files/map_name.h"
#include "daemon/server/asio_includes.h"

#include "daemon/server/daemon_service.h"
#include "daemon/server/pose_server_counters.h"
#include "daemon/server/pose_server_options.h"
#include "daemon/server/pose_session.h"

namespace wsdf::daemon {

/// Carries out one request line of the pose protocol (docs/PROTOCOL.md) for a session: parses the JSON,
/// validates the arguments, asks the DaemonService, and queues the reply on the session. Every reply
/// carries `class` and echoes the request's `id`; a bad request gets an ERROR object and the session stays
/// open. Replies the service sends later (from any thread) are posted back to `executor` and dropped if the
/// session has gone. Runs on the server's strand.
class PoseRequestHandler {
 public:
  PoseRequestHandler(DaemonService* service, const PoseServerOptions& options,
                     std::shared_ptr<PoseServerCounters> counters, boost::asio::any_io_executor executor);

  void Handle(const std::shared_ptr<PoseSession>& session, std::string_view line);

  /// The VERSION banner sent on connect (and in reply to `version`).
  static nlohmann::json VersionObject();
  /// {"class":"ERROR","code":…,"message":…} (+ "request" when not empty).
  static nlohmann::json ErrorObject(std::string_view code, std::string_view message,
                                    std::string_view request = {});

  static constexpr int kProtocolMajor = 1;
  static constexpr int kProtocolMinor = 0;

 private:
  nlohmann::json Subscribe(PoseSession& session, const nlohmann::json& request);
  nlohmann::json Status() const;
  /// Checks the arguments and starts an asynchronous service call; nullopt-like empty object when started.
  nlohmann::json StartServiceCall(const std::shared_ptr<PoseSession>& session, const std::string& name,
                                  const nlohmann::json& request);
  ReplyCallback ReplyTo(const std::shared_ptr<PoseSession>& session, std::string reply_class,
                        nlohmann::json reply);
  void CountMalformed();

  DaemonService* service_;
  double max_subscribe_rate_hz_;
  std::shared_ptr<PoseServerCounters> counters_;
  boost::asio::any_io_executor executor_;
};

}  // namespace wsdf::daemon
