#include "daemon/live_view/live_view_server.h"

#include <chrono>
#include <cmath>
#include <future>
#include <utility>

#include <spdlog/spdlog.h>

#include "daemon/live_view/foxglove_messages.h"
#include "daemon/live_view/foxglove_wire.h"

namespace wsdf::daemon {
namespace {

namespace asio = boost::asio;
using boost::system::error_code;
using nlohmann::json;

// A trajectory pose is kept when the robot moved this far (or turned this much) since the last kept one.
constexpr double kTrajectoryStepM = 0.05;
constexpr double kTrajectoryStepRad = 0.035;

}  // namespace

std::shared_ptr<LiveViewServer> LiveViewServer::Create(asio::io_context& io, LiveViewOptions options,
                                                       DaemonService* service, std::string page_html) {
  return std::shared_ptr<LiveViewServer>(
      new LiveViewServer(io, std::move(options), service, std::move(page_html)));
}

LiveViewServer::LiveViewServer(asio::io_context& io, LiveViewOptions options, DaemonService* service,
                               std::string page_html)
    : options_(std::move(options)),
      service_(service),
      page_(std::make_shared<const std::string>(std::move(page_html))),
      strand_(asio::make_strand(io)),
      acceptor_(strand_),
      map_timer_(strand_),
      status_timer_(strand_),
      map_(options_.map_resolution_m, options_.map_max_cells) {}

LiveViewServer::~LiveViewServer() = default;

std::string LiveViewServer::Start() {
  const std::string prefix =
      "live view: " + options_.bind_address + ":" + std::to_string(options_.port) + ": ";
  error_code error;
  const asio::ip::address address = asio::ip::make_address(options_.bind_address, error);
  if (error) return prefix + error.message();
  const asio::ip::tcp::endpoint endpoint(address, static_cast<unsigned short>(options_.port));
  acceptor_.open(endpoint.protocol(), error);
  if (!error) acceptor_.set_option(asio::socket_base::reuse_address(true), error);
  if (!error) acceptor_.bind(endpoint, error);
  if (!error) acceptor_.listen(asio::socket_base::max_listen_connections, error);
  if (error) return prefix + error.message();
  bound_port_ = acceptor_.local_endpoint().port();
  asio::post(strand_, [self = shared_from_this()] {
    self->AcceptNext();
    self->ArmTimer(self->map_timer_, self->options_.map_period_s, &LiveViewServer::OnMapTimer);
    self->ArmTimer(self->status_timer_, self->options_.status_period_s, &LiveViewServer::OnStatusTimer);
  });
  return {};
}

void LiveViewServer::Stop() {
  if (stopped_.exchange(true)) return;
  auto done = std::make_shared<std::promise<void>>();
  auto future = done->get_future();
  asio::post(strand_, [self = shared_from_this(), done] {
    error_code ignored;
    self->acceptor_.close(ignored);
    self->map_timer_.cancel();
    self->status_timer_.cancel();
    auto sessions = std::move(self->sessions_);
    for (auto& [raw, session] : sessions) session->Close();
    done->set_value();
  });
  // The io_context may already be stopped (or this may be its own thread): do not wait for ever.
  future.wait_for(std::chrono::seconds(2));
}

void LiveViewServer::AcceptNext() {
  acceptor_.async_accept(
      strand_, [self = shared_from_this()](const error_code& error, asio::ip::tcp::socket socket) {
        if (self->stopped_ || error == asio::error::operation_aborted) return;
        if (error) {
          spdlog::warn("live view: accept failed: {}", error.message());
          self->AcceptNext();
          return;
        }
        if (self->sessions_.size() >= static_cast<std::size_t>(self->options_.max_clients)) {
          ++self->counters_.refused_full;
          if (std::uint64_t suppressed = 0; self->refused_log_.Allow(&suppressed)) {
            spdlog::warn("live view: refused a connection, {} clients already ({} more not logged)",
                         self->sessions_.size(), suppressed);
          }
          error_code ignored;
          socket.close(ignored);
        } else {
          ++self->counters_.accepted;
          auto session = std::make_shared<LiveViewSession>(
              std::move(socket), static_cast<std::size_t>(self->options_.max_client_queue_bytes), self->page_,
              std::weak_ptr<LiveViewSessionListener>(std::shared_ptr<LiveViewSessionListener>(
                  self, static_cast<LiveViewSessionListener*>(self.get()))),
              &self->counters_);
          self->sessions_.emplace(session.get(), session);
          session->Start();
        }
        self->AcceptNext();
      });
}

void LiveViewServer::Publish(const PoseMessage& pose, const LaserScan& scan_base, bool inserted) {
  if (stopped_) return;
  auto observation = std::make_shared<const Observation>(Observation{pose, scan_base, inserted});
  asio::post(strand_, [self = shared_from_this(), observation = std::move(observation)] {
    self->OnObservation(observation);
  });
}

void LiveViewServer::OnObservation(const std::shared_ptr<const Observation>& observation) {
  if (observation->pose.state == TrackingState::kRelocalised) {  // The map frame may have moved.
    map_.Clear();
    trajectory_.clear();
    trajectory_changed_ = true;
  }
  latest_ = observation;
  const PoseMessage& pose = observation->pose;
  const Pose2D T_map_base(pose.x_m, pose.y_m, pose.yaw_rad);
  if (observation->inserted) map_.AddScan(T_map_base, observation->scan_base);
  if (trajectory_.empty() ||
      (trajectory_.back().translation() - T_map_base.translation()).norm() >= kTrajectoryStepM ||
      std::abs(trajectory_.back().yaw() - T_map_base.yaw()) >= kTrajectoryStepRad) {
    trajectory_.push_back(T_map_base);
    trajectory_changed_ = true;
    if (trajectory_.size() > static_cast<std::size_t>(options_.max_trajectory_poses)) {
      std::vector<Pose2D> thinned;
      for (std::size_t i = 0; i < trajectory_.size(); i += 2) thinned.push_back(trajectory_[i]);
      thinned.push_back(trajectory_.back());
      trajectory_ = std::move(thinned);
    }
  }
  for (const LiveViewChannel channel :
       {LiveViewChannel::kPose, LiveViewChannel::kTransforms, LiveViewChannel::kScan}) {
    if (!HasSubscribers(channel)) continue;
    for (auto& [part, payload] : Messages(channel))
      FanOut(channel, part, pose.sensor_stamp_ns, std::move(payload));
  }
}

std::vector<std::pair<std::uint32_t, std::string>> LiveViewServer::Messages(LiveViewChannel channel) const {
  std::vector<std::pair<std::uint32_t, std::string>> out;
  if (channel == LiveViewChannel::kMap) {
    if (!map_json_.empty()) out.emplace_back(0, map_json_);
    return out;
  }
  if (channel == LiveViewChannel::kStatus) {
    if (!status_json_.empty()) out.emplace_back(0, status_json_);
    return out;
  }
  if (latest_ == nullptr) return out;
  const PoseMessage& pose = latest_->pose;
  const std::int64_t stamp_ns = pose.sensor_stamp_ns;
  switch (channel) {
    case LiveViewChannel::kPose:
      out.emplace_back(0, PoseInFrameJson(pose));
      break;
    case LiveViewChannel::kTransforms: {
      const Pose2D T_map_odom(pose.odom_x_m, pose.odom_y_m, pose.odom_yaw_rad);
      const Pose2D T_odom_base = T_map_odom.inverse() * Pose2D(pose.x_m, pose.y_m, pose.yaw_rad);
      out.emplace_back(0, FrameTransformJson(stamp_ns, pose.frame_id, pose.odom_frame_id, T_map_odom));
      out.emplace_back(1, FrameTransformJson(stamp_ns, pose.odom_frame_id, pose.child_frame_id, T_odom_base));
      break;
    }
    case LiveViewChannel::kScan:
      out.emplace_back(0, LaserScanJson(stamp_ns, pose.child_frame_id, latest_->scan_base));
      break;
    case LiveViewChannel::kTrajectory:
      out.emplace_back(0, PosesInFrameJson(stamp_ns, pose.frame_id, trajectory_));
      break;
    default:
      break;
  }
  return out;
}

void LiveViewServer::OnMapTimer() {
  const std::int64_t stamp_ns = latest_ ? latest_->pose.sensor_stamp_ns : 0;
  if (map_.changed() && HasSubscribers(LiveViewChannel::kMap)) {
    map_json_ = GridJson(stamp_ns, latest_ ? latest_->pose.frame_id : "map", map_.Render());
    map_stamp_ns_ = stamp_ns;
    FanOut(LiveViewChannel::kMap, 0, stamp_ns, map_json_);
  }
  if (trajectory_changed_ && HasSubscribers(LiveViewChannel::kTrajectory)) {
    trajectory_changed_ = false;
    for (auto& [part, payload] : Messages(LiveViewChannel::kTrajectory)) {
      FanOut(LiveViewChannel::kTrajectory, part, stamp_ns, std::move(payload));
    }
  }
}

void LiveViewServer::OnStatusTimer() {
  {
    const json counters = {{"clients", sessions_.size()},
                           {"accepted", counters_.accepted},
                           {"refused_full", counters_.refused_full},
                           {"refused_subprotocol", counters_.refused_subprotocol},
                           {"pages_served", counters_.pages_served},
                           {"http_errors", counters_.http_errors},
                           {"dropped_slow", counters_.dropped_slow},
                           {"bad_messages", counters_.bad_messages},
                           {"replaced_messages", counters_.replaced_messages},
                           {"messages_sent", counters_.messages_sent},
                           {"service_calls", counters_.service_calls},
                           {"map_cells", map_.occupied_cells()}};
    std::lock_guard lock(counters_mutex_);
    counters_json_ = counters;
  }
  if (!HasSubscribers(LiveViewChannel::kStatus)) return;
  json status = service_->Status();
  if (latest_) {
    status["tracking"] = {{"state", ToString(latest_->pose.state)},
                          {"match_score", latest_->pose.match_score},
                          {"seq", latest_->pose.seq}};
  }
  status_json_ = status.dump();
  FanOut(LiveViewChannel::kStatus, 0, latest_ ? latest_->pose.sensor_stamp_ns : 0, status_json_);
}

void LiveViewServer::ArmTimer(asio::steady_timer& timer, double period_s, void (LiveViewServer::*handler)()) {
  timer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(period_s)));
  timer.async_wait([self = shared_from_this(), &timer, period_s, handler](const error_code& error) {
    if (error || self->stopped_) return;
    ((*self).*handler)();
    self->ArmTimer(timer, period_s, handler);
  });
}

bool LiveViewServer::HasSubscribers(LiveViewChannel channel) const {
  const auto id = static_cast<std::uint32_t>(channel);
  for (const auto& [raw, session] : sessions_) {
    for (const auto& [subscription, channel_id] : session->subscriptions()) {
      if (channel_id == id) return true;
    }
  }
  return false;
}

OutgoingFrame LiveViewServer::DataFrame(std::uint32_t subscription_id, std::int64_t stamp_ns,
                                        std::shared_ptr<const std::string> payload) {
  const MessageDataHeader header = EncodeMessageDataHeader(
      subscription_id, static_cast<std::uint64_t>(std::max<std::int64_t>(stamp_ns, 0)));
  return OutgoingFrame{true, std::string(header.begin(), header.end()), std::move(payload)};
}

void LiveViewServer::FanOut(LiveViewChannel channel, std::uint32_t part, std::int64_t stamp_ns,
                            std::string payload) {
  const auto shared = std::make_shared<const std::string>(std::move(payload));
  const auto id = static_cast<std::uint32_t>(channel);
  for (const auto& [raw, session] : sessions_) {
    for (const auto& [subscription, channel_id] : session->subscriptions()) {
      if (channel_id == id) session->OfferData(subscription, part, DataFrame(subscription, stamp_ns, shared));
    }
  }
}

void LiveViewServer::SendLatest(LiveViewSession& session, std::uint32_t subscription_id,
                                LiveViewChannel channel) {
  if (channel == LiveViewChannel::kMap && map_.changed()) {
    map_json_ = GridJson(latest_ ? latest_->pose.sensor_stamp_ns : 0, "map", map_.Render());
  }
  const std::int64_t stamp_ns = latest_ ? latest_->pose.sensor_stamp_ns : 0;
  for (auto& [part, payload] : Messages(channel)) {
    session.OfferData(
        subscription_id, part,
        DataFrame(subscription_id, stamp_ns, std::make_shared<const std::string>(std::move(payload))));
  }
}

void LiveViewServer::OnSessionClosed(LiveViewSession* session) { sessions_.erase(session); }

nlohmann::json LiveViewServer::CountersJson() const {
  std::lock_guard lock(counters_mutex_);
  return counters_json_;
}

}  // namespace wsdf::daemon
