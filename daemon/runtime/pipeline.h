#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <boost/asio/io_context.hpp>
#pragma GCC diagnostic pop

#include <spdlog/logger.h>

#include "core/common/clock_mapper.h"
#include "core/front_end/front_end.h"
#include "daemon/config/daemon_config.h"
#include "daemon/runtime/back_end_worker.h"
#include "daemon/runtime/bounded_queue.h"
#include "daemon/runtime/can_input.h"
#include "daemon/runtime/latency_recorder.h"
#include "daemon/runtime/localisation_mode.h"
#include "daemon/runtime/odometry_wait_buffer.h"
#include "daemon/runtime/rate_limited_logger.h"
#include "daemon/runtime/scan_observation.h"
#include "daemon/runtime/sensor_event.h"
#include "daemon/runtime/sensor_to_scan.h"
#include "daemon/runtime/time_ordering_stage.h"
#include "daemon/server/daemon_service.h"
#include "drivers/robosense/robosense_driver.h"
#include "drivers/robosense/udp_packet_source.h"

namespace wsdf::runtime {

/// Liveness of the pipeline as the supervisor sees it.
struct PipelineHealth {
  bool lidar_delivering = false;  ///< A scan was produced within lidar_silent_timeout_s.
  bool can_delivering = false;    ///< A CAN frame arrived within can.silent_timeout_s.
  bool front_end_alive = false;   ///< The front-end thread ran its loop recently.
  bool io_alive = false;          ///< The io_context thread ran a posted handler recently.
  bool any_scan = false;          ///< At least one pose was published.
};

/// The running daemon: sensor I/O on an Asio io_context thread (UdpPacketSource → RoboSenseDriver, the CAN
/// input, and whatever else is bound to io(), e.g. the pose server), the front-end on its own thread
/// (SCHED_FIFO when permitted: time ordering → SensorToScan → FrontEnd → pose), and the back-end worker.
/// Queues: sensor events → front-end (drop oldest), front-end → back-end (drop oldest), saves (refused when
/// full). Implements DaemonService for the pose server. Start/Stop from one (the supervising) thread.
/// With state.load_state the daemon runs in localisation mode: Start() loads the saved state before any
/// socket opens, every scan goes through LocalisationMode (core Localiser against the frozen submaps)
/// instead of the front-end and the back-end, and nothing is saved (save_map is refused, Stop writes
/// nothing): the loaded map is never written.
class Pipeline : public daemon::DaemonService {
 public:
  using PoseListener = std::function<void(const daemon::PoseMessage&)>;

  Pipeline(const DaemonConfig& config, std::shared_ptr<spdlog::logger> logger);
  ~Pipeline() override;
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  /// The io_context that Start() runs on its thread; bind servers to it before Start().
  boost::asio::io_context& io() { return io_; }
  /// Called on the front-end thread with every published pose (e.g. PoseServer::Publish). Before Start().
  void SetPoseListener(PoseListener listener) { pose_listener_ = std::move(listener); }
  /// Called on the front-end thread with every published pose and its scan (e.g. the live view). Before
  /// Start().
  void SetScanObserver(ScanObserver observer) { scan_observer_ = std::move(observer); }
  /// Called by Stop() after the final save, before the io_context stops (e.g. PoseServer::Stop). Before
  /// Start().
  void SetStopHook(std::function<void()> hook) { stop_hook_ = std::move(hook); }
  /// Adds `status[key] = provider()` to Status() (e.g. the pose server's counters). Before Start().
  void AddStatusSection(std::string key, std::function<nlohmann::json()> provider) {
    status_sections_.emplace_back(std::move(key), std::move(provider));
  }

  /// With state.load_state: loads the saved state (localisation mode); an error message (which file, what
  /// is wrong) on failure. Call before opening any server; Start() calls it when it was not.
  std::string LoadState();
  /// Loads the saved state (LoadState), opens the sockets and starts the threads; an error message
  /// (nothing started) on failure.
  std::string Start();
  /// Stops the inputs, drains the queues through the front-end and back-end, saves the final map (when
  /// configured), stops the io_context and joins every thread. Returns false when the final save failed.
  bool Stop();

  PipelineHealth Health() const;
  /// One line for the log and STATUS=: state, rates, drops, latency, CPU.
  std::string StatusLine() const;
  /// Updates the rates and CPU figures; call about once a second from the supervisor.
  void UpdateRates();

  // DaemonService
  std::optional<daemon::PoseMessage> LatestPose() const override;
  nlohmann::json Status() const override;
  void SaveMap(const std::string& name, daemon::ReplyCallback done) override;
  void Relocalise(daemon::ReplyCallback done) override;
  void SetPose(double x_m, double y_m, double yaw_rad, daemon::ReplyCallback done) override;

  /// Ports the UDP source bound (resolves 0 in tests).
  std::uint16_t msop_port() const { return udp_ ? udp_->bound_port(0) : 0; }

 private:
  void OnLidarFrame(LidarFrame&& frame);
  void OnCanFrame(const can::CanFrame& frame);
  void PushCanEvent(const can::CanFrame& frame, SensorTime stamp);
  void RunFrontEnd();
  void ProcessEvent(SensorEvent& event);
  /// Projects the waiting LiDAR frames that are ready (all of them when `flush`) and runs them.
  void ReleaseWaitingFrames(bool flush);
  void ProjectFrame(const SensorEvent& event);
  /// Whether LiDAR frames wait for the odometry: CAN is open and has not fallen silent.
  bool WaitsForOdometry() const;
  void ProcessScan(const ProjectedScan& scan, std::chrono::steady_clock::time_point completed_at);
  void Publish(const FrontEndResult& result, const ProjectedScan& scan);
  /// Localisation mode: the scan through the Localiser, its pose published.
  void LocaliseScan(const ProjectedScan& scan, std::chrono::steady_clock::time_point completed_at);
  /// Stamps, numbers and stores `message` with the pose T_map_base (and the odometry correction), then
  /// hands it to the pose listener. `T_map_base_unanchored` is before the set_pose re-anchoring.
  void Emit(daemon::PoseMessage* message, const Pose2D& T_map_base, const Pose2D& T_map_base_unanchored,
            const ProjectedScan& scan);
  /// After a scan was published: latency, counters, the scan observer.
  void AfterPublish(const ProjectedScan& scan, std::chrono::steady_clock::time_point completed_at,
                    bool inserted);
  daemon::TrackingState StateFor(const FrontEndResult& result);
  std::string ModeName() const;
  static double SecondsSince(const std::atomic<std::int64_t>& steady_ns);

  DaemonConfig config_;
  std::shared_ptr<spdlog::logger> logger_;
  RateLimitedLogger input_errors_;
  boost::asio::io_context io_;
  std::unique_ptr<robosense::RoboSenseDriver> driver_;
  std::unique_ptr<UdpPacketSource> udp_;
  std::unique_ptr<CanInput> can_input_;
  /// can.stamp_clock lidar: host receive time → LiDAR packet clock, fitted from every MSOP packet and
  /// applied to every CAN frame. Both run on the io thread, so the mapper lives there (no lock).
  std::unique_ptr<ClockMapper> clock_mapper_;
  /// CAN frames received before the fit holds (io thread): mapped and queued, in order, once it does, so
  /// that the odometry starts with the first CAN frame as wsdf-offline's does. At most
  /// kCanHeldUntilFit; beyond, the oldest is dropped (counted).
  std::vector<can::CanFrame> can_held_until_fit_;
  std::atomic<std::uint64_t> can_held_{0};
  std::atomic<std::uint64_t> can_dropped_before_fit_{0};
  std::optional<SensorTime> last_mapped_can_stamp_;  // io thread
  std::atomic<std::uint64_t> can_clock_clamped_{0};
  BoundedQueue<SensorEvent> sensor_queue_;
  BackEndWorker back_end_;
  PoseListener pose_listener_;
  ScanObserver scan_observer_;
  std::function<void()> stop_hook_;
  std::vector<std::pair<std::string, std::function<nlohmann::json()>>> status_sections_;
  std::thread io_thread_;
  std::thread front_end_thread_;
  std::chrono::steady_clock::time_point start_time_;
  std::chrono::steady_clock::time_point last_packet_time_;  // io thread only

  // Front-end thread state.
  std::unique_ptr<SensorToScan> sensor_to_scan_;
  std::unique_ptr<FrontEnd> front_end_;
  std::unique_ptr<LocalisationMode> localisation_;  // Set by Start() with state.load_state; then fixed.
  TimeOrderingStage lidar_order_;
  TimeOrderingStage can_order_{TimeOrderingStage::EqualStamps::kAccept};
  ProjectedScan projected_;
  OdometryWaitBuffer odometry_wait_;
  SensorEvent released_;  // The slot a waiting frame is released into.

  // Shared state.
  std::atomic<bool> started_{false};
  std::atomic<bool> relocalised_pending_{false};
  struct OrderCounters {
    std::atomic<std::uint64_t> out_of_order{0};
    std::atomic<std::uint64_t> duplicates{0};
  };
  OrderCounters lidar_order_stats_;
  OrderCounters can_order_stats_;
  std::string can_error_;  // Set by Start() when the CAN input could not be opened.
  std::atomic<bool> stopping_{false};
  std::atomic<std::int64_t> last_scan_steady_ns_{0};
  std::atomic<std::int64_t> last_can_steady_ns_{0};
  std::atomic<std::int64_t> front_end_heartbeat_ns_{0};
  std::atomic<std::int64_t> io_heartbeat_ns_{0};
  std::atomic<std::uint64_t> lidar_frames_{0};
  std::atomic<std::uint64_t> can_frames_{0};
  std::atomic<std::uint64_t> can_rejected_{0};
  std::atomic<std::uint64_t> scans_{0};
  std::atomic<std::uint64_t> events_processed_{0};  ///< Sensor events the front-end has finished with.
  std::atomic<std::uint64_t> frames_waiting_{0};    ///< LiDAR frames in odometry_wait_.
  std::atomic<std::uint64_t> lidar_only_scans_{0};
  std::atomic<double> lidar_rate_hz_{0.0};
  std::atomic<double> can_rate_hz_{0.0};
  std::atomic<double> pose_rate_hz_{0.0};
  std::atomic<double> cpu_recent_{0.0};
  std::atomic<double> cpu_since_start_{0.0};
  LatencyRecorder latency_;
  LatencyRecorder front_end_time_;
  // The latency's parts (status latency.breakdown_ms): frame completed → taken from the sensor queue →
  // released by the odometry wait → projected → matched (front_end_time_) → published to the listener.
  LatencyRecorder queue_time_;
  LatencyRecorder odometry_wait_time_;
  LatencyRecorder projection_time_;
  LatencyRecorder publish_time_;
  mutable std::mutex mutex_;  // Guards the members below.
  std::optional<daemon::PoseMessage> latest_pose_;
  std::optional<Pose2D> latest_T_map_base_;  // front-end map frame
  Pose2D T_user_map_;                        // set_pose re-anchoring of the map frame
  FrontEndStats front_end_stats_;
  SensorToScanStats sensor_to_scan_stats_;
  OdometryWaitStats odometry_wait_stats_;
  can::CanDecoderStats can_decoder_stats_;
  robosense::RoboSenseDriverStats driver_stats_;
  ClockMapperStats clock_stats_;
  std::optional<ClockFit> clock_fit_;
  std::uint64_t seq_ = 0;
  // Supervisor (UpdateRates) state.
  struct RateState;
  std::unique_ptr<RateState> rates_;
};

}  // namespace wsdf::runtime
