// LiveViewServer: what clients send (subscribe, unsubscribe, service calls).
#include <spdlog/spdlog.h>

#include "daemon/live_view/foxglove_wire.h"
#include "daemon/live_view/live_view_server.h"
#include "daemon/server/pose_request_handler.h"

namespace wsdf::daemon {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxSubscriptionsPerClient = 64;

std::string Printable(std::string_view text) {
  std::string out;
  for (const char c : text.substr(0, 120)) out.push_back(c >= 0x20 && c < 0x7f ? c : '?');
  return out;
}

json StatusOp(int level, std::string message) {
  return {{"op", "status"}, {"level", level}, {"message", std::move(message)}};
}

/// A number field as a uint32, or nullopt.
std::optional<std::uint32_t> Uint32Field(const json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number_unsigned()) return std::nullopt;
  const auto value = it->get<std::uint64_t>();
  if (value > 0xffffffffu) return std::nullopt;
  return static_cast<std::uint32_t>(value);
}

std::optional<double> FiniteNumber(const json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return std::nullopt;
  const double value = it->get<double>();
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

void LiveViewServer::OnWebSocketOpen(const std::shared_ptr<LiveViewSession>& session) {
#ifdef WSDF_RELEASE
  session->SendText(LiveViewServerInfo(WSDF_RELEASE).dump());
#else
  session->SendText(LiveViewServerInfo("unknown").dump());
#endif
  session->SendText(LiveViewAdvertise().dump());
  session->SendText(LiveViewAdvertiseServices().dump());
}

void LiveViewServer::OnTextMessage(const std::shared_ptr<LiveViewSession>& session, std::string_view text) {
  const json message = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!message.is_object() || !message.contains("op") || !message["op"].is_string()) {
    BadMessage(*session, "expected a JSON object with a string 'op': '" + Printable(text) + "'");
    return;
  }
  const std::string op = message["op"].get<std::string>();
  if (op == "subscribe") {
    Subscribe(*session, message);
  } else if (op == "unsubscribe") {
    Unsubscribe(*session, message);
  } else {
    BadMessage(*session, "unsupported op '" + Printable(op) + "'");
  }
}

void LiveViewServer::Subscribe(LiveViewSession& session, const json& message) {
  const auto list = message.find("subscriptions");
  if (list == message.end() || !list->is_array()) {
    BadMessage(session, "subscribe: 'subscriptions' must be an array");
    return;
  }
  for (const json& item : *list) {
    const std::optional<std::uint32_t> id = item.is_object() ? Uint32Field(item, "id") : std::nullopt;
    const std::optional<std::uint32_t> channel_id =
        item.is_object() ? Uint32Field(item, "channelId") : std::nullopt;
    const std::optional<LiveViewChannel> channel =
        channel_id ? LiveViewChannelFromId(*channel_id) : std::nullopt;
    if (!id || !channel) {
      BadMessage(session, "subscribe: each subscription needs an 'id' and a known 'channelId'");
      continue;
    }
    auto& subscriptions = session.subscriptions();
    if (subscriptions.count(*id) != 0) {
      BadMessage(session, "subscribe: subscription id " + std::to_string(*id) + " is in use");
      continue;
    }
    if (subscriptions.size() >= kMaxSubscriptionsPerClient) {
      BadMessage(session, "subscribe: at most 64 subscriptions per client");
      continue;
    }
    subscriptions.emplace(*id, *channel_id);
    SendLatest(session, *id, *channel);
  }
}

void LiveViewServer::Unsubscribe(LiveViewSession& session, const json& message) {
  const auto list = message.find("subscriptionIds");
  if (list == message.end() || !list->is_array()) {
    BadMessage(session, "unsubscribe: 'subscriptionIds' must be an array");
    return;
  }
  for (const json& item : *list) {
    if (!item.is_number_unsigned() || session.subscriptions().erase(item.get<std::uint32_t>()) == 0) {
      BadMessage(session, "unsubscribe: unknown subscription id " + Printable(item.dump()));
      continue;
    }
    session.ForgetSubscription(item.get<std::uint32_t>());
  }
}

void LiveViewServer::OnBinaryMessage(const std::shared_ptr<LiveViewSession>& session,
                                     std::span<const std::uint8_t> bytes) {
  std::string error;
  const std::optional<ServiceCallRequest> call = ParseServiceCallRequest(bytes, &error);
  if (!call) {
    BadMessage(*session, error);
    return;
  }
  const auto fail = [&](const std::string& problem) {
    ++counters_.bad_messages;
    session->SendText(json{
        {"op", "serviceCallFailure"},
        {"serviceId", call->service_id},
        {"callId", call->call_id},
        {"message",
         problem}}.dump());
  };
  if (call->encoding != "json") {
    fail("unsupported encoding '" + Printable(call->encoding) + "' (only json)");
    return;
  }
  const json request = call->payload.empty() ? json::object() : json::parse(call->payload, nullptr, false);
  if (!request.is_object()) {
    fail("the request must be a JSON object");
    return;
  }
  CallService(session, call->service_id, call->call_id, request);
}

void LiveViewServer::CallService(const std::shared_ptr<LiveViewSession>& session, std::uint32_t service_id,
                                 std::uint32_t call_id, const json& request) {
  ++counters_.service_calls;
  ReplyCallback done = ReplyTo(session, service_id, call_id);
  switch (static_cast<LiveViewService>(service_id)) {
    case LiveViewService::kSaveMap: {
      const auto name = request.find("name");
      if (name == request.end() || !name->is_string() || !IsValidMapName(name->get<std::string>())) {
        done(ServiceReply{false, "'name' must be 1 to 64 of [A-Za-z0-9_-] (a name, never a path)", {}});
        return;
      }
      service_->SaveMap(name->get<std::string>(), std::move(done));
      return;
    }
    case LiveViewService::kRelocalise:
      service_->Relocalise(std::move(done));
      return;
    case LiveViewService::kSetPose: {
      const std::optional<double> x = FiniteNumber(request, "x"), y = FiniteNumber(request, "y"),
                                  yaw = FiniteNumber(request, "yaw");
      if (!x || !y || !yaw) {
        done(ServiceReply{false, "'x', 'y' (m) and 'yaw' (rad) are required finite numbers", {}});
        return;
      }
      service_->SetPose(*x, *y, *yaw, std::move(done));
      return;
    }
  }
  done(ServiceReply{false, "unknown service id " + std::to_string(service_id), {}});
}

ReplyCallback LiveViewServer::ReplyTo(const std::shared_ptr<LiveViewSession>& session,
                                      std::uint32_t service_id, std::uint32_t call_id) {
  return [strand = strand_, weak = std::weak_ptr<LiveViewSession>(session), service_id,
          call_id](ServiceReply result) {
    boost::asio::post(strand, [weak, service_id, call_id, result = std::move(result)] {
      const std::shared_ptr<LiveViewSession> target = weak.lock();
      if (target == nullptr || target->closed()) return;
      if (!result.ok) {
        target->SendText(json{{"op", "serviceCallFailure"},
                              {"serviceId", service_id},
                              {"callId", call_id},
                              {"message", result.error.empty() ? "the daemon refused" : result.error}}
                             .dump());
        return;
      }
      json response = {{"ok", true}};
      if (result.details.is_object()) response.update(result.details);
      target->SendControl(OutgoingFrame{true,
                                        {},
                                        std::make_shared<const std::string>(EncodeServiceCallResponse(
                                            service_id, call_id, "json", response.dump()))});
    });
  };
}

void LiveViewServer::BadMessage(LiveViewSession& session, const std::string& problem) {
  ++counters_.bad_messages;
  if (std::uint64_t suppressed = 0; bad_message_log_.Allow(&suppressed)) {
    spdlog::info("live view: bad client message: {} ({} more not logged)", problem, suppressed);
  }
  session.SendText(StatusOp(2, problem).dump());
}

}  // namespace wsdf::daemon
