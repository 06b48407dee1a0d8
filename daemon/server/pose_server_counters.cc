#include "daemon/server/pose_server_counters.h"

namespace wsdf::daemon {

PoseServerCounters::Values PoseServerCounters::Snapshot() const {
  constexpr auto kRelaxed = std::memory_order_relaxed;
  Values values;
  values.clients_connected = clients_connected.load(kRelaxed);
  values.clients_accepted = clients_accepted.load(kRelaxed);
  values.clients_rejected = clients_rejected.load(kRelaxed);
  values.clients_dropped_slow = clients_dropped_slow.load(kRelaxed);
  values.requests = requests.load(kRelaxed);
  values.requests_malformed = requests_malformed.load(kRelaxed);
  values.requests_unknown = requests_unknown.load(kRelaxed);
  values.request_lines_too_long = request_lines_too_long.load(kRelaxed);
  values.poses_published = poses_published.load(kRelaxed);
  values.poses_sent = poses_sent.load(kRelaxed);
  values.poses_superseded = poses_superseded.load(kRelaxed);
  values.bytes_sent = bytes_sent.load(kRelaxed);
  values.accept_errors = accept_errors.load(kRelaxed);
  return values;
}

nlohmann::json PoseServerCounters::ToJson() const {
  const Values v = Snapshot();
  return {
      {"clients_connected", v.clients_connected},
      {"clients_accepted", v.clients_accepted},
      {"clients_rejected", v.clients_rejected},
      {"clients_dropped_slow", v.clients_dropped_slow},
      {"requests", v.requests},
      {"requests_malformed", v.requests_malformed},
      {"requests_unknown", v.requests_unknown},
      {"request_lines_too_long", v.request_lines_too_long},
      {"poses_published", v.poses_published},
      {"poses_sent", v.poses_sent},
      {"poses_superseded", v.poses_superseded},
      {"bytes_sent", v.bytes_sent},
      {"accept_errors", v.accept_errors},
  };
}

}  // namespace wsdf::daemon
