#pragma once

#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "daemon/server/pose_message.h"

namespace wsdf::daemon {

/// The reply to a request that the pipeline carries out (save_map, relocalise, set_pose): `ok` with a
/// JSON object of details, or an error message for the client.
struct ServiceReply {
  bool ok = false;
  std::string error;       ///< Set when !ok; one line, for people.
  nlohmann::json details;  ///< An object (may be empty) merged into the reply when ok.
};

using ReplyCallback = std::function<void(ServiceReply)>;

/// What the pose server asks of the running daemon. Implemented by the runtime (the pipeline), and by a
/// fake in the server's tests. Every call is made on the server's io_context thread and must return
/// promptly: work that takes time (writing a map, relocalising) is queued to the pipeline and `done` is
/// called later, from any thread, exactly once. The server copes with `done` arriving after the client
/// has gone.
class DaemonService {
 public:
  virtual ~DaemonService() = default;

  /// The latest pose, if any scan has been processed.
  virtual std::optional<PoseMessage> LatestPose() const = 0;
  /// The daemon's status: an object with at least "state", "uptime_s", sensor rates, drop counters.
  virtual nlohmann::json Status() const = 0;
  /// Saves the map under `name` (already validated by the server: [A-Za-z0-9_-]{1,64}) in the state
  /// directory; `done` gets the written files in details.
  virtual void SaveMap(const std::string& name, ReplyCallback done) = 0;
  /// Starts a global relocalisation; `done` is called when it is accepted or refused (not when it ends).
  virtual void Relocalise(ReplyCallback done) = 0;
  /// Sets the robot's pose in the map frame (a prior for tracking).
  virtual void SetPose(double x_m, double y_m, double yaw_rad, ReplyCallback done) = 0;
};

}  // namespace wsdf::daemon
