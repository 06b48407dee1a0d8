#include "tools/ctl/ctl_command.h"

#include <optional>

#include "core/common/stamped_pose2d.h"
#include "daemon/files/tum_trajectory_file.h"
#include "tools/ctl/pose_client.h"

namespace wsdf::ctl {
namespace {

using nlohmann::json;
constexpr int kRequestId = 1;

/// Connects and checks the banner; an ExitCode other than kExitOk on failure.
int Open(const CtlTarget& target, PoseClient* client, std::ostream& err) {
  std::string error;
  if (target.tcp_host_port.empty()) {
    error = client->ConnectUnix(target.unix_socket_path, target.timeout);
  } else {
    const std::size_t colon = target.tcp_host_port.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == target.tcp_host_port.size()) {
      err << "wsdf-ctl: --tcp expects HOST:PORT, got '" << target.tcp_host_port << "'\n";
      return kExitUsage;
    }
    std::string host = target.tcp_host_port.substr(0, colon);
    if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    error = client->ConnectTcp(host, target.tcp_host_port.substr(colon + 1), target.timeout);
  }
  if (!error.empty()) {
    err << "wsdf-ctl: " << error << "\n";
    return kExitCannotConnect;
  }
  std::string line;
  if (client->ReadLine(&line, target.timeout) != PoseClient::ReadResult::kLine) {
    err << "wsdf-ctl: no banner from the daemon\n";
    return kExitTimeout;
  }
  const json banner = json::parse(line, nullptr, false);
  if (banner.is_object() && banner.value("class", "") == "ERROR") {
    err << "wsdf-ctl: the daemon refused the connection: " << banner.value("message", "") << "\n";
    return kExitDaemonError;
  }
  if (!banner.is_object() || banner.value("class", "") != "VERSION" || banner.value("proto_major", 0) != 1) {
    err << "wsdf-ctl: unexpected banner (not a wsdf-slamd pose socket, protocol 1.x): " << line << "\n";
    return kExitDaemonError;
  }
  return kExitOk;
}

/// Waits for the object whose id is `id` (skipping streamed POSE objects); nullopt on timeout or close.
std::optional<json> AwaitReply(PoseClient& client, int id, std::chrono::milliseconds timeout,
                               std::string* raw) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || client.ReadLine(raw, left) != PoseClient::ReadResult::kLine) return std::nullopt;
    json reply = json::parse(*raw, nullptr, false);
    if (reply.is_object() && reply.contains("id") && reply["id"] == id) return reply;
  }
}

int Report(const json& reply, const std::string& raw, std::ostream& out, std::ostream& err) {
  if (reply.value("class", "") == "ERROR") {
    err << "wsdf-ctl: " << reply.value("code", "error") << ": " << reply.value("message", "") << "\n";
    return kExitDaemonError;
  }
  out << raw << "\n";
  return kExitOk;
}

}  // namespace

int RunRequest(const CtlTarget& target, json request, std::ostream& out, std::ostream& err) {
  PoseClient client;
  if (const int code = Open(target, &client, err); code != kExitOk) return code;
  request["id"] = kRequestId;
  if (!client.WriteLine(request.dump(), target.timeout)) {
    err << "wsdf-ctl: cannot send the request\n";
    return kExitTimeout;
  }
  std::string raw;
  const std::optional<json> reply = AwaitReply(client, kRequestId, target.timeout, &raw);
  if (!reply) {
    err << "wsdf-ctl: no reply within " << target.timeout.count() << " ms\n";
    return kExitTimeout;
  }
  return Report(*reply, raw, out, err);
}

int RunSubscribe(const CtlTarget& target, const SubscribeOptions& options, std::ostream& out,
                 std::ostream& err) {
  PoseClient client;
  if (const int code = Open(target, &client, err); code != kExitOk) return code;
  json request = {{"request", "subscribe"}, {"id", kRequestId}};
  if (options.rate_hz > 0.0) request["rate_hz"] = options.rate_hz;
  std::string raw;
  if (!client.WriteLine(request.dump(), target.timeout)) return kExitTimeout;
  const std::optional<json> reply = AwaitReply(client, kRequestId, target.timeout, &raw);
  if (!reply) {
    err << "wsdf-ctl: no reply to subscribe within " << target.timeout.count() << " ms\n";
    return kExitTimeout;
  }
  if (reply->value("class", "") != "SUBSCRIBED") return Report(*reply, raw, out, err);
  const PoseClient::Timeout idle =
      options.idle_timeout.count() > 0 ? PoseClient::Timeout(options.idle_timeout) : std::nullopt;
  for (std::uint64_t received = 0; options.count == 0 || received < options.count;) {
    const PoseClient::ReadResult result = client.ReadLine(&raw, idle);
    if (result != PoseClient::ReadResult::kLine) {
      err << "wsdf-ctl: "
          << (result == PoseClient::ReadResult::kTimeout ? "no pose in time" : "connection closed")
          << " after " << received << " poses\n";
      return kExitTimeout;
    }
    const json pose = json::parse(raw, nullptr, false);
    if (!pose.is_object() || pose.value("class", "") != "POSE") continue;
    out << (options.tum ? PoseToTumLine(pose) : raw + "\n") << std::flush;
    ++received;
  }
  return kExitOk;
}

std::string PoseToTumLine(const json& pose) {
  StampedPose2D stamped;
  stamped.stamp_s = pose.value("sensor_stamp_s", 0.0);
  stamped.pose = Pose2D(pose.value("x", 0.0), pose.value("y", 0.0), pose.value("yaw", 0.0));
  return FormatTumTrajectory({&stamped, 1});
}

}  // namespace wsdf::ctl
