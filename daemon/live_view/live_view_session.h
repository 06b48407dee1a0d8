#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "daemon/live_view/beast_includes.h"
#include "daemon/live_view/live_view_outbox.h"
#include "daemon/live_view/live_view_session_listener.h"

namespace wsdf::daemon {

/// Counters of the live view, shared by the server and its sessions (all on the server's strand).
struct LiveViewCounters {
  std::uint64_t accepted = 0;
  std::uint64_t refused_full = 0;
  std::uint64_t refused_subprotocol = 0;
  std::uint64_t pages_served = 0;
  std::uint64_t http_errors = 0;
  std::uint64_t dropped_slow = 0;
  std::uint64_t bad_messages = 0;
  std::uint64_t replaced_messages =
      0;  ///< Data messages a slow client never got (a newer one replaced them).
  std::uint64_t messages_sent = 0;
  std::uint64_t service_calls = 0;
};

/// One TCP connection to the live view. It reads one HTTP request: a WebSocket upgrade offering a Foxglove
/// subprotocol becomes a Foxglove session (anything else offered is refused with HTTP 400); `GET /` gets the
/// page; other requests get 404/405. A Foxglove session writes from a LiveViewOutbox, one message at a time:
/// it never holds more than its latest message per subscription plus a bounded control queue, and is
/// dropped when that queue overflows. Everything runs on the socket's executor (the server's strand).
class LiveViewSession : public std::enable_shared_from_this<LiveViewSession> {
 public:
  using Socket = boost::asio::ip::tcp::socket;

  LiveViewSession(Socket socket, std::size_t max_queue_bytes, std::shared_ptr<const std::string> page,
                  std::weak_ptr<LiveViewSessionListener> listener, LiveViewCounters* counters);

  /// Reads the HTTP request.
  void Start();
  /// Queues a control message (JSON text or binary); drops the client when its queue is full.
  void SendControl(OutgoingFrame frame);
  void SendText(std::string text);
  /// Sets the latest message of (subscription, part); see LiveViewOutbox::OfferLatest.
  void OfferData(std::uint32_t subscription_id, std::uint32_t part, OutgoingFrame frame);
  /// Closes the connection; pending handlers finish quietly. Tells the listener once.
  void Close();

  /// subscription id → channel id.
  std::map<std::uint32_t, std::uint32_t>& subscriptions() { return subscriptions_; }
  /// Drops the unsent messages of a subscription (unsubscribe).
  void ForgetSubscription(std::uint32_t subscription_id);
  const std::string& subprotocol() const { return subprotocol_; }
  bool closed() const { return closed_; }

  /// Parts of one subscription that keep separate latest messages (e.g. map→odom and odom→base_link).
  static constexpr std::uint64_t kPartsPerSubscription = 4;

 private:
  using Stream = boost::beast::tcp_stream;
  using Request = boost::beast::http::request<boost::beast::http::string_body>;

  void OnRequest(boost::beast::error_code error);
  void Upgrade();
  void Respond(boost::beast::http::status status, std::string content_type, std::string body);
  void ReadMessage();
  void OnMessage(boost::beast::error_code error);
  void Pump();

  std::optional<Stream> stream_;
  std::optional<boost::beast::websocket::stream<Stream>> ws_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  std::shared_ptr<boost::beast::http::response<boost::beast::http::string_body>> response_;
  std::shared_ptr<const std::string> page_;
  std::weak_ptr<LiveViewSessionListener> listener_;
  LiveViewCounters* counters_;
  LiveViewOutbox outbox_;
  std::optional<OutgoingFrame> in_flight_;
  std::string subprotocol_;
  std::map<std::uint32_t, std::uint32_t> subscriptions_;
  bool writing_ = false;
  bool open_ = false;  ///< The WebSocket handshake succeeded.
  bool closed_ = false;
};

}  // namespace wsdf::daemon
