#include "daemon/live_view/live_view_options.h"

#include <cmath>

#include "daemon/server/asio_includes.h"

namespace wsdf::daemon {
namespace {

bool InRange(double value, double low, double high) {
  return std::isfinite(value) && value >= low && value <= high;
}

}  // namespace

std::string LiveViewOptions::Validate() const {
  if (enabled) {
    boost::system::error_code error;
    boost::asio::ip::make_address(bind_address, error);
    if (error) return "bind_address: '" + bind_address + "' is not an IPv4 or IPv6 address";
  }
  if (port < 0 || port > 65535) return "port: expected 0..65535 (0 = any free port)";
  if (max_clients < 1 || max_clients > 1024) return "max_clients: expected 1..1024";
  if (max_client_queue_bytes < 64 * 1024 || max_client_queue_bytes > 64 * 1024 * 1024) {
    return "max_client_queue_bytes: expected 65536..67108864";
  }
  if (!InRange(map_period_s, 0.1, 3600.0)) return "map_period_s: expected 0.1..3600";
  if (!InRange(map_resolution_m, 0.01, 10.0)) return "map_resolution_m: expected 0.01..10";
  if (map_max_cells < 16 || map_max_cells > 8192) return "map_max_cells: expected 16..8192";
  if (max_trajectory_poses < 2 || max_trajectory_poses > 1000000) {
    return "max_trajectory_poses: expected 2..1000000";
  }
  if (!InRange(status_period_s, 0.1, 3600.0)) return "status_period_s: expected 0.1..3600";
  return {};
}

}  // namespace wsdf::daemon
