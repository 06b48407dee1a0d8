#pragma once

#include <string>

namespace wsdf::daemon {

/// The live view (daemon/live_view): a Foxglove WebSocket server and the daemon's own map page on one TCP
/// port. Off unless the configuration turns it on; loopback by default. Defaults are the shipped
/// configuration (docs/PROTOCOL.md, "Live view"). Value type.
struct LiveViewOptions {
  bool enabled = false;
  /// Loopback by default; another address only when the configuration says so (no authentication).
  std::string bind_address = "127.0.0.1";
  /// 0 picks a free port (tests); LiveViewServer::port() tells which.
  int port = 8765;
  /// Connections beyond this are refused (HTTP 503) and closed.
  int max_clients = 16;
  /// Bytes of control messages (advertise, service replies, ...) queued for one client; a client over it
  /// is dropped. Data messages are never queued: each subscription holds only its latest message.
  int max_client_queue_bytes = 1024 * 1024;
  /// The map (foxglove.Grid) is sent when it changed, at most once per this period.
  double map_period_s = 1.0;
  /// Cell size of the live map picture, metres.
  double map_resolution_m = 0.1;
  /// The live map covers at most this many cells per side (the part around the first pose).
  int map_max_cells = 2000;
  /// Poses kept for the trajectory channel (older ones are thinned out, every second one dropped).
  int max_trajectory_poses = 5000;
  /// The daemon status channel is sent at this period.
  double status_period_s = 1.0;

  /// An empty string when the options are usable, else "key: problem" for the first bad field.
  std::string Validate() const;
};

}  // namespace wsdf::daemon
