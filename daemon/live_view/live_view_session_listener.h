#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

namespace wsdf::daemon {

class LiveViewSession;

/// What a live-view session tells its server (LiveViewServer). Called on the server's strand.
class LiveViewSessionListener {
 public:
  virtual ~LiveViewSessionListener() = default;
  /// The WebSocket handshake succeeded: send serverInfo and the advertisements.
  virtual void OnWebSocketOpen(const std::shared_ptr<LiveViewSession>& session) = 0;
  virtual void OnTextMessage(const std::shared_ptr<LiveViewSession>& session, std::string_view text) = 0;
  virtual void OnBinaryMessage(const std::shared_ptr<LiveViewSession>& session,
                               std::span<const std::uint8_t> bytes) = 0;
  /// Once per session, when it closed for any reason.
  virtual void OnSessionClosed(LiveViewSession* session) = 0;
};

}  // namespace wsdf::daemon
