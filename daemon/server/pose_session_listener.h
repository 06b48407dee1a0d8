#pragma once

#include <memory>
#include <string_view>

namespace wsdf::daemon {

class PoseSession;

/// What a PoseSession tells its server. Called on the session's executor (the server's strand).
class PoseSessionListener {
 public:
  virtual ~PoseSessionListener() = default;
  /// One complete request line (without '\n' or a trailing '\r').
  virtual void OnRequestLine(const std::shared_ptr<PoseSession>& session, std::string_view line) = 0;
  /// A line went over the limit; its bytes up to the next '\n' are discarded.
  virtual void OnLineTooLong(const std::shared_ptr<PoseSession>& session) = 0;
  /// The session closed (peer gone, I/O error, dropped as slow, or server stop). Called once.
  virtual void OnSessionClosed(PoseSession* session) = 0;
};

}  // namespace wsdf::daemon
