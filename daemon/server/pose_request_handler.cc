#include "daemon/server/pose_request_handler.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "daemon/server/asio_includes.h"

#include "daemon/server/pose_json.h"

#ifndef WSDF_RELEASE
#define WSDF_RELEASE "unknown"
#endif

namespace wsdf::daemon {
namespace {

using nlohmann::json;

/// The number at `request[key]`: nullopt when absent; sets `*error` when present but not a finite number.
std::optional<double> NumberField(const json& request, const char* key, std::string* error) {
  const auto it = request.find(key);
  if (it == request.end()) return std::nullopt;
  if (!it->is_number() || !std::isfinite(it->get<double>())) {
    *error = std::string("'") + key + "' must be a finite number";
    return std::nullopt;
  }
  return it->get<double>();
}

}  // namespace

PoseRequestHandler::PoseRequestHandler(DaemonService* service, const PoseServerOptions& options,
                                       std::shared_ptr<PoseServerCounters> counters,
                                       boost::asio::any_io_executor executor)
    : service_(service),
      max_subscribe_rate_hz_(options.max_subscribe_rate_hz),
      counters_(std::move(counters)),
      executor_(std::move(executor)) {}

json PoseRequestHandler::VersionObject() {
  return {{"class", "VERSION"},
          {"server", "wsdf-slamd"},
          {"release", WSDF_RELEASE},
          {"proto_major", kProtocolMajor},
          {"proto_minor", kProtocolMinor}};
}

json PoseRequestHandler::ErrorObject(std::string_view code, std::string_view message,
                                     std::string_view request) {
  json error = {{"class", "ERROR"}, {"code", code}, {"message", message}};
  if (!request.empty()) error["request"] = request;
  return error;
}

void PoseRequestHandler::CountMalformed() {
  counters_->requests_malformed.fetch_add(1, std::memory_order_relaxed);
}

void PoseRequestHandler::Handle(const std::shared_ptr<PoseSession>& session, std::string_view line) {
  counters_->requests.fetch_add(1, std::memory_order_relaxed);
  const json request = json::parse(line, nullptr, /*allow_exceptions=*/false);
  json reply;
  if (request.is_discarded()) {
    CountMalformed();
    reply = ErrorObject("malformed_json", "the request is not valid JSON");
  } else if (!request.is_object()) {
    CountMalformed();
    reply = ErrorObject("not_an_object", "a request is a JSON object: {\"request\":\"get_pose\"}");
  } else if (!request.contains("request") || !request["request"].is_string()) {
    CountMalformed();
    reply = ErrorObject("missing_request", "the object has no string field 'request'");
  } else {
    const std::string name = request["request"].get<std::string>();
    if (name == "get_pose") {
      const std::optional<PoseMessage> pose = service_->LatestPose();
      reply =
          pose ? PoseToJson(*pose) : ErrorObject("no_pose", "no pose yet: no scan has been processed", name);
    } else if (name == "subscribe") {
      reply = Subscribe(*session, request);
    } else if (name == "unsubscribe") {
      session->Unsubscribe();
      reply = {{"class", "UNSUBSCRIBED"}};
    } else if (name == "status") {
      reply = Status();
    } else if (name == "version") {
      reply = VersionObject();
    } else if (name == "save_map" || name == "relocalise" || name == "set_pose") {
      reply = StartServiceCall(session, name, request);
      if (reply.empty()) return;  // The service replies later.
    } else {
      counters_->requests_unknown.fetch_add(1, std::memory_order_relaxed);
      reply = ErrorObject("unknown_request", "unknown request '" + name + "'", name);
    }
  }
  if (request.is_object() && request.contains("id")) reply["id"] = request["id"];
  session->Send(ToProtocolLine(reply));
}

json PoseRequestHandler::Subscribe(PoseSession& session, const json& request) {
  std::string error;
  const double requested_hz = NumberField(request, "rate_hz", &error).value_or(0.0);
  if (!error.empty() || requested_hz < 0.0) {
    CountMalformed();
    return ErrorObject("invalid_argument", error.empty() ? "'rate_hz' must be >= 0" : error, "subscribe");
  }
  const double rate_hz = requested_hz > 0.0 ? std::min(requested_hz, max_subscribe_rate_hz_) : 0.0;
  session.Subscribe(rate_hz);
  return {{"class", "SUBSCRIBED"}, {"rate_hz", rate_hz}};
}

json PoseRequestHandler::Status() const {
  json status = service_->Status();
  if (!status.is_object()) status = json{{"daemon", std::move(status)}};
  status["class"] = "STATUS";
  status["pose_server"] = counters_->ToJson();
  return status;
}

json PoseRequestHandler::StartServiceCall(const std::shared_ptr<PoseSession>& session,
                                          const std::string& name, const json& request) {
  json reply = {{"request", name}};
  if (request.contains("id")) reply["id"] = request["id"];
  if (name == "save_map") {
    const auto it = request.find("name");
    if (it == request.end() || !it->is_string() || !IsValidMapName(it->get<std::string>())) {
      CountMalformed();
      return ErrorObject("invalid_argument", "'name' must be 1 to 64 of [A-Za-z0-9_-] (a name, never a path)",
                         name);
    }
    reply["name"] = it->get<std::string>();
    service_->SaveMap(it->get<std::string>(), ReplyTo(session, "SAVE_MAP", std::move(reply)));
  } else if (name == "relocalise") {
    service_->Relocalise(ReplyTo(session, "RELOCALISE", std::move(reply)));
  } else {
    std::string error;
    const std::optional<double> x = NumberField(request, "x", &error);
    const std::optional<double> y = NumberField(request, "y", &error);
    const std::optional<double> yaw = NumberField(request, "yaw", &error);
    if (!x || !y || !yaw) {
      CountMalformed();
      return ErrorObject("invalid_argument",
                         error.empty() ? "'x', 'y' (m) and 'yaw' (rad) are required numbers" : error, name);
    }
    reply.update(json{{"x", *x}, {"y", *y}, {"yaw", *yaw}});
    service_->SetPose(*x, *y, *yaw, ReplyTo(session, "SET_POSE", std::move(reply)));
  }
  return json();
}

ReplyCallback PoseRequestHandler::ReplyTo(const std::shared_ptr<PoseSession>& session,
                                          std::string reply_class, json reply) {
  return [executor = executor_, weak = std::weak_ptr<PoseSession>(session),
          reply_class = std::move(reply_class), reply = std::move(reply)](ServiceReply result) mutable {
    boost::asio::post(executor, [weak, reply_class = std::move(reply_class), reply = std::move(reply),
                                 result = std::move(result)]() mutable {
      const std::shared_ptr<PoseSession> target = weak.lock();
      if (target == nullptr) return;
      json out;
      if (result.ok) {
        out = json{{"class", reply_class}};
        if (result.details.is_object()) out.update(result.details);
        reply.erase("request");
        out.update(reply);  // The request's own fields (name, x, y, yaw, id) win over the details.
      } else {
        out = ErrorObject("service_error", result.error.empty() ? "the daemon refused" : result.error,
                          reply.value("request", ""));
        if (reply.contains("id")) out["id"] = reply["id"];
      }
      target->Send(ToProtocolLine(out));
    });
  };
}

}  // namespace wsdf::daemon
