#include "tests/daemon/server/fake_daemon_service.h"

#include <utility>

namespace wsdf::daemon {

std::optional<PoseMessage> FakeDaemonService::LatestPose() const {
  std::lock_guard lock(mutex_);
  return latest_pose_;
}

nlohmann::json FakeDaemonService::Status() const {
  std::lock_guard lock(mutex_);
  return {{"state", latest_pose_ ? std::string(ToString(latest_pose_->state)) : std::string("initialising")},
          {"uptime_s", 12.5},
          {"lidar_rate_hz", 10.0},
          {"can_rate_hz", 0.0},
          {"drops", {{"scans", 0}}}};
}

void FakeDaemonService::SaveMap(const std::string& name, ReplyCallback done) {
  ServiceReply reply;
  {
    std::lock_guard lock(mutex_);
    saved_map_names_.push_back(name);
  }
  if (name.rfind("fail", 0) == 0) {
    reply.error = "cannot write the map: disk full (fake)";
  } else {
    reply.ok = true;
    reply.details = {
        {"files",
         {"/var/lib/wsdf-slamd/maps/" + name + ".png", "/var/lib/wsdf-slamd/maps/" + name + ".yaml"}}};
  }
  Reply(std::move(done), std::move(reply));
}

void FakeDaemonService::Relocalise(ReplyCallback done) {
  {
    std::lock_guard lock(mutex_);
    ++relocalise_calls_;
  }
  Reply(std::move(done), ServiceReply{true, "", {{"accepted", true}}});
}

void FakeDaemonService::SetPose(double x_m, double y_m, double yaw_rad, ReplyCallback done) {
  {
    std::lock_guard lock(mutex_);
    set_poses_.push_back({x_m, y_m, yaw_rad});
  }
  Reply(std::move(done), ServiceReply{true, "", nlohmann::json::object()});
}

void FakeDaemonService::Reply(ReplyCallback done, ServiceReply reply) {
  {
    std::lock_guard lock(mutex_);
    if (defer_replies_) {
      pending_.emplace_back(std::move(done), std::move(reply));
      return;
    }
  }
  done(std::move(reply));
}

void FakeDaemonService::SetLatestPose(const PoseMessage& pose) {
  std::lock_guard lock(mutex_);
  latest_pose_ = pose;
}

void FakeDaemonService::set_defer_replies(bool defer) {
  std::lock_guard lock(mutex_);
  defer_replies_ = defer;
}

int FakeDaemonService::CompletePending() {
  std::vector<std::pair<ReplyCallback, ServiceReply>> pending;
  {
    std::lock_guard lock(mutex_);
    pending.swap(pending_);
  }
  for (auto& [done, reply] : pending) done(std::move(reply));
  return static_cast<int>(pending.size());
}

std::vector<std::string> FakeDaemonService::saved_map_names() const {
  std::lock_guard lock(mutex_);
  return saved_map_names_;
}

int FakeDaemonService::relocalise_calls() const {
  std::lock_guard lock(mutex_);
  return relocalise_calls_;
}

std::vector<std::array<double, 3>> FakeDaemonService::set_poses() const {
  std::lock_guard lock(mutex_);
  return set_poses_;
}

PoseMessage SyntheticPose(std::uint64_t seq) {
  PoseMessage pose;
  const double s = static_cast<double>(seq);
  pose.seq = seq;
  pose.sensor_stamp_ns = 1'700'000'000'000'000'000 + static_cast<std::int64_t>(seq) * 100'000'000;
  pose.host_stamp_ns = pose.sensor_stamp_ns + 2'500'000;
  pose.x_m = 0.1 * s;
  pose.y_m = -0.05 * s;
  pose.yaw_rad = 0.01 * s;
  pose.odom_x_m = 0.5;
  pose.odom_y_m = -0.25;
  pose.odom_yaw_rad = 0.02;
  pose.covariance = {0.0004, 0.00001, 0.0, 0.00001, 0.0009, 0.0, 0.0, 0.0, 0.0001};
  pose.state = TrackingState::kTracking;
  pose.match_score = 0.875;
  return pose;
}

}  // namespace wsdf::daemon
