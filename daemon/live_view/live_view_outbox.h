#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wsdf::daemon {

/// One WebSocket message to send: a text or binary frame made of a small header (e.g. the 13-byte
/// messageData header) and a payload shared between the clients that get the same message.
struct OutgoingFrame {
  bool binary = false;
  std::string header;
  std::shared_ptr<const std::string> payload;

  std::size_t size() const { return header.size() + (payload ? payload->size() : 0); }
};

/// What one live-view client has waiting to be written, bounded two ways. Control messages (serverInfo,
/// advertise, service replies, status) queue in order up to a byte limit; past it the client must be
/// dropped. Data messages never queue: each key (a subscription, or a part of one) holds only its latest
/// message, which replaces an unsent older one — a slow client gets the latest pose and map, never a
/// backlog. Next() gives control messages first, then the data slots oldest first. Not thread-safe.
class LiveViewOutbox {
 public:
  explicit LiveViewOutbox(std::size_t max_control_bytes) : max_control_bytes_(max_control_bytes) {}

  /// Queues a control message; false (nothing queued) when it would exceed the byte limit.
  bool PushControl(OutgoingFrame frame);
  /// Sets the latest data message of `key`, replacing an unsent one (counted in replaced()).
  void OfferLatest(std::uint64_t key, OutgoingFrame frame);
  /// Drops the unsent data messages whose key satisfies key / key_divisor == group (an unsubscribe).
  void RemoveGroup(std::uint64_t group, std::uint64_t key_divisor);
  /// The next message to write, if any.
  std::optional<OutgoingFrame> Next();

  bool empty() const { return control_.empty() && latest_.empty(); }
  std::size_t control_bytes() const { return control_bytes_; }
  std::size_t data_slots() const { return latest_.size(); }
  /// Data messages overwritten before they were sent.
  std::uint64_t replaced() const { return replaced_; }

 private:
  struct Slot {
    std::uint64_t key = 0;
    OutgoingFrame frame;
  };

  std::size_t max_control_bytes_;
  std::deque<OutgoingFrame> control_;
  std::size_t control_bytes_ = 0;
  std::vector<Slot> latest_;  // Oldest offer first; a replaced message keeps its place.
  std::uint64_t replaced_ = 0;
};

}  // namespace wsdf::daemon
