#pragma once

#include <array>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "daemon/server/daemon_service.h"

namespace wsdf::daemon {

/// A DaemonService for the pose server's tests and for tests/…/pose_server_fixture: holds a latest pose,
/// answers status, records save_map / relocalise / set_pose calls. `save_map` of a name starting with
/// "fail" is refused. With `defer_replies`, the callbacks are kept until CompletePending() (to test replies
/// that arrive after the client left). Thread-safe.
class FakeDaemonService : public DaemonService {
 public:
  std::optional<PoseMessage> LatestPose() const override;
  nlohmann::json Status() const override;
  void SaveMap(const std::string& name, ReplyCallback done) override;
  void Relocalise(ReplyCallback done) override;
  void SetPose(double x_m, double y_m, double yaw_rad, ReplyCallback done) override;

  void SetLatestPose(const PoseMessage& pose);
  void set_defer_replies(bool defer);
  /// Calls every deferred callback with success; returns how many.
  int CompletePending();

  std::vector<std::string> saved_map_names() const;
  int relocalise_calls() const;
  std::vector<std::array<double, 3>> set_poses() const;

 private:
  void Reply(ReplyCallback done, ServiceReply reply);

  mutable std::mutex mutex_;
  std::optional<PoseMessage> latest_pose_;
  bool defer_replies_ = false;
  std::vector<std::pair<ReplyCallback, ServiceReply>> pending_;
  std::vector<std::string> saved_map_names_;
  int relocalise_calls_ = 0;
  std::vector<std::array<double, 3>> set_poses_;
};

/// A pose with every field set from `seq` (x = seq·0.1 m, yaw = seq·0.01 rad, …), for tests.
PoseMessage SyntheticPose(std::uint64_t seq);

}  // namespace wsdf::daemon
