#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

namespace wsdf::ctl {

/// wsdf-ctl's exit codes (docs/PROTOCOL.md, "wsdf-ctl").
enum ExitCode : int {
  kExitOk = 0,
  kExitDaemonError = 1,  ///< The daemon answered with an ERROR object.
  kExitUsage = 2,        ///< Bad command line.
  kExitCannotConnect = 3,
  kExitTimeout = 4,  ///< No reply in time, or the daemon closed the connection.
};

/// Where the daemon listens and how long to wait.
struct CtlTarget {
  std::string unix_socket_path = "/run/wsdf-slamd/pose.sock";
  std::string tcp_host_port;  ///< "HOST:PORT"; when set, used instead of the Unix socket.
  std::chrono::milliseconds timeout{5000};
};

/// One request and its reply: connects, reads the banner, sends `request` (with an id), waits for the reply
/// with that id and prints it as one JSON line on `out`. Errors go to `err`. Returns an ExitCode.
int RunRequest(const CtlTarget& target, nlohmann::json request, std::ostream& out, std::ostream& err);

struct SubscribeOptions {
  double rate_hz = 0.0;     ///< 0 = every pose.
  std::uint64_t count = 0;  ///< Stop after this many poses; 0 = until interrupted.
  bool tum = false;         ///< `stamp x y z qx qy qz qw` lines instead of JSON.
  /// Give up when no pose arrives for this long; 0 waits forever.
  std::chrono::milliseconds idle_timeout{0};
};

/// Subscribes and prints each POSE (JSON line, or a TUM line with the sensor stamp). Returns an ExitCode.
int RunSubscribe(const CtlTarget& target, const SubscribeOptions& options, std::ostream& out,
                 std::ostream& err);

/// A POSE object as one TUM line (6 decimals for stamp and position, 9 for the quaternion; z = 0).
std::string PoseToTumLine(const nlohmann::json& pose);

}  // namespace wsdf::ctl
