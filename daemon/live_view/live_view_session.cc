#include "daemon/live_view/live_view_session.h"

#include <array>
#include <chrono>
#include <utility>

#include "daemon/live_view/foxglove_wire.h"

namespace wsdf::daemon {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;

constexpr auto kRequestTimeout = std::chrono::seconds(10);
constexpr std::size_t kMaxRequestHeaderBytes = 8 * 1024;
constexpr std::size_t kMaxRequestBodyBytes = 4 * 1024;
constexpr std::size_t kMaxClientMessageBytes = 64 * 1024;

}  // namespace

LiveViewSession::LiveViewSession(Socket socket, std::size_t max_queue_bytes,
                                 std::shared_ptr<const std::string> page,
                                 std::weak_ptr<LiveViewSessionListener> listener, LiveViewCounters* counters)
    : stream_(std::in_place, std::move(socket)),
      page_(std::move(page)),
      listener_(std::move(listener)),
      counters_(counters),
      outbox_(max_queue_bytes) {}

void LiveViewSession::Start() {
  parser_.emplace();
  parser_->header_limit(kMaxRequestHeaderBytes);
  parser_->body_limit(kMaxRequestBodyBytes);
  stream_->expires_after(kRequestTimeout);
  http::async_read(
      *stream_, buffer_, *parser_,
      [self = shared_from_this()](beast::error_code error, std::size_t) { self->OnRequest(error); });
}

void LiveViewSession::OnRequest(beast::error_code error) {
  if (closed_) return;
  if (error) {
    if (error != http::error::end_of_stream) ++counters_->http_errors;
    Close();
    return;
  }
  const Request& request = parser_->get();
  if (websocket::is_upgrade(request)) {
    Upgrade();
    return;
  }
  if (request.method() != http::verb::get && request.method() != http::verb::head) {
    Respond(http::status::method_not_allowed, "text/plain", "only GET\n");
  } else if (request.target() == "/" || request.target() == "/index.html") {
    ++counters_->pages_served;
    Respond(http::status::ok, "text/html; charset=utf-8", *page_);
  } else {
    Respond(http::status::not_found, "text/plain", "not found; the live view is at /\n");
  }
}

void LiveViewSession::Upgrade() {
  const Request& request = parser_->get();
  const auto offered = request[http::field::sec_websocket_protocol];
  const std::optional<std::string> chosen =
      ChooseFoxgloveSubprotocol(std::string_view(offered.data(), offered.size()));
  if (!chosen) {
    ++counters_->refused_subprotocol;
    Respond(http::status::bad_request, "text/plain",
            "WebSocket subprotocol foxglove.websocket.v1 or foxglove.sdk.v1 required\n");
    return;
  }
  subprotocol_ = *chosen;
  stream_->expires_never();
  ws_.emplace(std::move(*stream_));
  stream_.reset();
  ws_->set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_->set_option(
      websocket::stream_base::decorator([protocol = subprotocol_](websocket::response_type& response) {
        response.set(http::field::sec_websocket_protocol, protocol);
        response.set(http::field::server, "wsdf-slamd");
      }));
  ws_->read_message_max(kMaxClientMessageBytes);
  ws_->async_accept(request, [self = shared_from_this()](beast::error_code accept_error) {
    if (self->closed_) return;
    if (accept_error) {
      ++self->counters_->http_errors;
      self->Close();
      return;
    }
    self->open_ = true;
    if (auto listener = self->listener_.lock()) listener->OnWebSocketOpen(self);
    self->ReadMessage();
    self->Pump();
  });
}

void LiveViewSession::Respond(http::status status, std::string content_type, std::string body) {
  const Request& request = parser_->get();
  response_ = std::make_shared<http::response<http::string_body>>(status, request.version());
  response_->set(http::field::server, "wsdf-slamd");
  response_->set(http::field::content_type, content_type);
  response_->set(http::field::cache_control, "no-store");
  response_->keep_alive(false);
  const bool head = request.method() == http::verb::head;
  response_->body() = std::move(body);
  response_->prepare_payload();
  if (head) response_->body().clear();
  http::async_write(*stream_, *response_, [self = shared_from_this()](beast::error_code, std::size_t) {
    if (self->closed_) return;
    beast::error_code ignored;
    self->stream_->socket().shutdown(Socket::shutdown_send, ignored);
    self->Close();
  });
}

void LiveViewSession::ReadMessage() {
  ws_->async_read(
      buffer_, [self = shared_from_this()](beast::error_code error, std::size_t) { self->OnMessage(error); });
}

void LiveViewSession::OnMessage(beast::error_code error) {
  if (closed_) return;
  if (error) {
    if (error == websocket::error::message_too_big) ++counters_->bad_messages;
    Close();
    return;
  }
  auto listener = listener_.lock();
  const auto data = buffer_.cdata();
  if (listener && ws_->got_text()) {
    listener->OnTextMessage(shared_from_this(),
                            std::string_view(static_cast<const char*>(data.data()), data.size()));
  } else if (listener) {
    listener->OnBinaryMessage(shared_from_this(),
                              std::span(static_cast<const std::uint8_t*>(data.data()), data.size()));
  }
  buffer_.consume(buffer_.size());
  if (!closed_) ReadMessage();
}

void LiveViewSession::SendControl(OutgoingFrame frame) {
  if (closed_) return;
  if (!outbox_.PushControl(std::move(frame))) {
    ++counters_->dropped_slow;
    Close();
    return;
  }
  Pump();
}

void LiveViewSession::SendText(std::string text) {
  SendControl(OutgoingFrame{false, {}, std::make_shared<const std::string>(std::move(text))});
}

void LiveViewSession::OfferData(std::uint32_t subscription_id, std::uint32_t part, OutgoingFrame frame) {
  if (closed_) return;
  const std::uint64_t replaced_before = outbox_.replaced();
  outbox_.OfferLatest(std::uint64_t{subscription_id} * kPartsPerSubscription + part, std::move(frame));
  counters_->replaced_messages += outbox_.replaced() - replaced_before;
  Pump();
}

void LiveViewSession::ForgetSubscription(std::uint32_t subscription_id) {
  outbox_.RemoveGroup(subscription_id, kPartsPerSubscription);
}

void LiveViewSession::Pump() {
  if (closed_ || !open_ || writing_) return;
  in_flight_ = outbox_.Next();
  if (!in_flight_) return;
  writing_ = true;
  ws_->binary(in_flight_->binary);
  const std::string_view payload = in_flight_->payload ? std::string_view(*in_flight_->payload) : "";
  const std::array<boost::asio::const_buffer, 2> buffers{boost::asio::buffer(in_flight_->header),
                                                         boost::asio::buffer(payload.data(), payload.size())};
  ws_->async_write(buffers, [self = shared_from_this()](beast::error_code error, std::size_t) {
    self->writing_ = false;
    self->in_flight_.reset();
    if (self->closed_) return;
    if (error) {
      self->Close();
      return;
    }
    ++self->counters_->messages_sent;
    self->Pump();
  });
}

void LiveViewSession::Close() {
  if (closed_) return;
  closed_ = true;
  beast::error_code ignored;
  if (ws_) {
    beast::get_lowest_layer(*ws_).socket().shutdown(Socket::shutdown_both, ignored);
    beast::get_lowest_layer(*ws_).socket().close(ignored);
  } else if (stream_) {
    stream_->socket().close(ignored);
  }
  if (auto listener = listener_.lock()) listener->OnSessionClosed(this);
}

}  // namespace wsdf::daemon
