#include "daemon/runtime/pipeline.h"

#include <cmath>
#include <cstdio>
#include <future>
#include <utility>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/post.hpp>
#pragma GCC diagnostic pop

#include "core/relocalisation/bow_loop_closure_proposer.h"
#include "core/slam/slam_system.h"
#include "daemon/files/vocabulary_file.h"
#include "daemon/runtime/process_cpu_meter.h"
#include "daemon/runtime/realtime_setup.h"
#include "drivers/robosense/robosense_angle_file.h"

namespace wsdf::runtime {
namespace {

using SteadyClock = std::chrono::steady_clock;

std::int64_t SteadyNs(SteadyClock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

/// The covariance sent when the pose was not matched (a prediction): large, i.e. unknown.
constexpr double kUnknownVariance = 1.0e4;

/// LiDAR frames waiting for the CAN odometry to cover their last point (OdometryWaitBuffer): at most this
/// many, each at most this long (host time). CAN at 100 Hz covers a frame within about 10 ms of its last
/// packet; at start-up with can.stamp_clock lidar the CAN frames are held until the clock fit holds
/// (clock_fit.min_span_s, 0.5 s by default), which these bounds cover up to a replay at ~3x. A bus later
/// than this is not waited for (the frame's pose is extrapolated, or has no odometry).
constexpr std::size_t kOdometryWaitFrames = 16;
constexpr auto kOdometryMaxWait = std::chrono::milliseconds(1000);

/// CAN frames held until the LiDAR clock fit holds (can.stamp_clock lidar): ~0.5 s of a 300 frame/s bus.
constexpr std::size_t kCanHeldUntilFit = 1024;

std::uint64_t DriverRejections(const robosense::RoboSenseDriverStats& s) {
  return s.msop_wrong_length + s.msop_wrong_header + s.msop_bad_block_flag + s.msop_bad_azimuth +
         s.msop_bad_timestamp + s.difop_rejected + s.unknown_port;
}

}  // namespace

/// What UpdateRates() remembers between calls (supervisor thread only).
struct Pipeline::RateState {
  SteadyClock::time_point last = SteadyClock::now();
  std::uint64_t lidar_frames = 0, can_frames = 0, scans = 0;
  ProcessCpuMeter cpu;
  std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> work;
};

Pipeline::Pipeline(const DaemonConfig& config, std::shared_ptr<spdlog::logger> logger)
    : config_(config),
      logger_(logger),
      input_errors_(logger, RateLimitOptions{static_cast<std::uint32_t>(config.runtime.log_burst),
                                             config.runtime.log_window_s}),
      sensor_queue_(static_cast<std::size_t>(config.runtime.sensor_queue_capacity), DropPolicy::kDropOldest),
      back_end_(BackEndWorkerOptions{static_cast<std::size_t>(config.runtime.back_end_queue_capacity),
                                     config.slam.back_end, config.front_end.wsdf_lm.map.resolution_m,
                                     config.state.directory, config.runtime.back_end_nice,
                                     config.state.save_state, config.runtime.back_end_threads}),
      odometry_wait_(kOdometryWaitFrames, kOdometryMaxWait),
      rates_(std::make_unique<RateState>()) {}

Pipeline::~Pipeline() {
  if (started_) Stop();
}

std::string Pipeline::LoadState() {
  if (config_.state.load_state.empty() || localisation_) return "";
  // Before any socket: a daemon told to localise in a map that cannot be loaded must not start (nor map
  // afresh and later save over the name it was given).
  const std::filesystem::path file =
      config_.state.directory / StateConfig::StateFileName(config_.state.load_state);
  std::string error;
  localisation_ = LocalisationMode::Load(file, config_.front_end, config_.localisation,
                                         config_.state.relocalisation_vocabulary, &error);
  if (!localisation_) return "state.load_state: " + error;
  logger_->info("localisation mode: {} loaded ({} submaps, {} nodes); the map is never written; {}",
                file.string(), localisation_->map().submaps.size(), localisation_->map().nodes.size(),
                localisation_->RelocalisationDescription());
  return "";
}

std::string Pipeline::Start() {
  start_time_ = SteadyClock::now();
  if (std::string error = LoadState(); !error.empty()) return error;
  if (!localisation_ && config_.state.save_state && !config_.state.relocalisation_vocabulary.empty()) {
    // Before any socket, as LoadState: a vocabulary that cannot be read is a configuration error.
    std::string error;
    std::shared_ptr<const Vocabulary> vocabulary =
        LoadVocabularyFile(config_.state.relocalisation_vocabulary, &error);
    if (!vocabulary) return "state.relocalisation_vocabulary: " + error;
    logger_->info("saved states will describe their submaps for relocalisation with {}",
                  config_.state.relocalisation_vocabulary.string());
    back_end_.SetDescriptionVocabulary(std::move(vocabulary), config_.localisation.appearance.relocaliser);
  }
  if (!localisation_ && !config_.state.loop_closure_vocabulary.empty()) {
    std::string error;
    std::shared_ptr<const Vocabulary> vocabulary =
        LoadVocabularyFile(config_.state.loop_closure_vocabulary, &error);
    if (!vocabulary) return "state.loop_closure_vocabulary: " + error;
    logger_->info("loop closures are also proposed by appearance with {}",
                  config_.state.loop_closure_vocabulary.string());
    back_end_.SetLoopClosureProposer(std::make_shared<BowLoopClosureProposer>(
        std::move(vocabulary), BowLoopClosureProposer::DefaultOptions()));
  }
  std::optional<robosense::RoboSenseCalibration> calibration;
  if (!config_.lidar.calibration_file.empty()) {
    robosense::AngleFileResult file = robosense::LoadAngleFile(config_.lidar.calibration_file);
    if (!file.calibration) return "lidar.calibration_file: " + file.error;
    calibration = file.calibration;
  }
  driver_ = std::make_unique<robosense::RoboSenseDriver>(
      config_.lidar, [this](LidarFrame&& frame) { OnLidarFrame(std::move(frame)); }, calibration);
  udp_ = std::make_unique<UdpPacketSource>(
      io_, config_.udp,
      [this](SensorTime t, std::uint16_t port, std::span<const std::uint8_t> payload) {
        last_packet_time_ = SteadyClock::now();
        const std::uint64_t rejected_before = DriverRejections(driver_->stats());
        driver_->OnPacket(port, payload, t);
        const robosense::RoboSenseDriverStats stats = driver_->stats();
        if (DriverRejections(stats) != rejected_before) {
          input_errors_.Log(spdlog::level::warn, "lidar",
                            "lidar: rejected a datagram of " + std::to_string(payload.size()) +
                                " bytes to port " + std::to_string(port));
        }
        std::lock_guard lock(mutex_);
        driver_stats_ = stats;
        if (clock_mapper_) {
          clock_stats_ = clock_mapper_->stats();
          clock_fit_ = clock_mapper_->fit();
        }
      },
      [this](UdpSourceStatus status) {
        if (status == UdpSourceStatus::kTimeout && !stopping_)
          logger_->warn("lidar: no MSOP datagram for {} s", config_.udp.data_timeout_s);
      });
  if (std::string error = udp_->Start(); !error.empty()) return "lidar: " + error;
  const bool can_enabled = config_.can.enabled;
  if (can_enabled && config_.can.stamp_clock == CanInputConfig::StampClock::kLidar) {
    clock_mapper_ = std::make_unique<ClockMapper>(config_.can.clock_fit);
    can_held_until_fit_.reserve(kCanHeldUntilFit);
    driver_->SetPacketClockCallback(
        [this](SensorTime host, SensorTime packet) { clock_mapper_->AddSample(host, packet); });
  }
  if (can_enabled) {
    std::string error;
    can_input_ = CanInput::Open(
        io_, config_.can.can.EffectiveSocketOptions(),
        [this](const can::CanFrame& frame) { OnCanFrame(frame); },
        [this](const std::string& message) {
          can_rejected_.fetch_add(1, std::memory_order_relaxed);
          input_errors_.Log(spdlog::level::warn, "can", "can: " + message);
        },
        &error);
    if (!can_input_) {
      can_error_ = error;
      logger_->error("can: {}; running LiDAR-only", error);
    }
  }
  sensor_to_scan_ =
      std::make_unique<SensorToScan>(config_.projection, can_enabled ? &config_.can.can : nullptr);
  // The SLAM system's front-end: matching against two overlapping active submaps (as wsdf-offline --slam).
  SlamSystemOptions slam_options = config_.slam;
  slam_options.front_end = config_.front_end;
  front_end_ = std::make_unique<FrontEnd>(SlamSystem::WithSubmaps(slam_options));
  if (config_.runtime.lock_memory) {
    if (std::string error = LockAllMemory(); !error.empty())
      logger_->warn("{}; memory stays pageable (allow it with LimitMEMLOCK=infinity)", error);
  }
  back_end_.SetFrontEndOptions(front_end_->options());
  if (!localisation_) back_end_.Start();
  front_end_thread_ = std::thread([this] { RunFrontEnd(); });
  rates_->work.emplace(io_.get_executor());
  io_heartbeat_ns_.store(SteadyNs(SteadyClock::now()));
  io_thread_ = std::thread([this] { io_.run(); });
  started_ = true;
  return "";
}

void Pipeline::OnLidarFrame(LidarFrame&& frame) {
  lidar_frames_.fetch_add(1, std::memory_order_relaxed);
  SensorEvent event;
  event.kind = SensorEvent::Kind::kLidar;
  event.lidar = std::move(frame);
  event.completed_at = last_packet_time_;
  sensor_queue_.Push(std::move(event));
}

void Pipeline::OnCanFrame(const can::CanFrame& frame) {
  can_frames_.fetch_add(1, std::memory_order_relaxed);
  last_can_steady_ns_.store(SteadyNs(SteadyClock::now()), std::memory_order_relaxed);
  if (!clock_mapper_) {
    PushCanEvent(frame, frame.stamp);
    return;
  }
  // Into the LiDAR's clock. Before the fit holds the frame is held (and placed in time once it does);
  // with a stale fit it cannot be placed and is dropped (counted in can.clock.unmapped_stale).
  const std::optional<SensorTime> stamp = clock_mapper_->Map(frame.stamp);
  if (!stamp) {
    if (clock_mapper_->fit()) return;
    if (can_held_until_fit_.size() == kCanHeldUntilFit) {
      can_held_until_fit_.erase(can_held_until_fit_.begin());
      can_dropped_before_fit_.fetch_add(1, std::memory_order_relaxed);
    }
    can_held_until_fit_.push_back(frame);
    can_held_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  for (const can::CanFrame& held : can_held_until_fit_) {
    if (const std::optional<SensorTime> held_stamp = clock_mapper_->Map(held.stamp))
      PushCanEvent(held, *held_stamp);
  }
  can_held_until_fit_.clear();
  PushCanEvent(frame, *stamp);
}

void Pipeline::PushCanEvent(const can::CanFrame& frame, SensorTime stamp) {
  if (clock_mapper_) {
    // A refit (more pairs, a better rate) can move the mapping back by a little: consecutive frames keep
    // their receive order (clamped to the previous stamp, counted) instead of being dropped as out of order.
    if (last_mapped_can_stamp_ && stamp < *last_mapped_can_stamp_) {
      stamp = *last_mapped_can_stamp_;
      can_clock_clamped_.fetch_add(1, std::memory_order_relaxed);
    }
    last_mapped_can_stamp_ = stamp;
  }
  SensorEvent event;
  event.kind = SensorEvent::Kind::kCan;
  event.can = frame;
  event.can.stamp = stamp;
  sensor_queue_.Push(std::move(event));
}

void Pipeline::RunFrontEnd() {
  if (config_.runtime.front_end_priority > 0) {
    if (std::string error = MakeCurrentThreadRealtime(config_.runtime.front_end_priority); !error.empty()) {
      logger_->warn(
          "front-end thread: {}; running at normal priority (allow it with LimitRTPRIO or CAP_SYS_NICE)",
          error);
    } else {
      logger_->info("front-end thread: SCHED_FIFO priority {}", config_.runtime.front_end_priority);
    }
  }
  SensorEvent event;
  for (;;) {
    front_end_heartbeat_ns_.store(SteadyNs(SteadyClock::now()), std::memory_order_relaxed);
    // While frames wait for the odometry, wake up often enough to release them after their longest wait.
    const auto timeout =
        odometry_wait_.empty() ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5);
    if (sensor_queue_.PopFor(&event, timeout)) {
      if (event.kind == SensorEvent::Kind::kLidar) event.popped_at = SteadyClock::now();
      ProcessEvent(event);
      events_processed_.fetch_add(1, std::memory_order_release);
    } else if (sensor_queue_.closed() && sensor_queue_.size() == 0) {
      ReleaseWaitingFrames(true);
      return;
    } else {
      ReleaseWaitingFrames(false);
    }
  }
}

bool Pipeline::WaitsForOdometry() const {
  return can_input_ != nullptr && sensor_to_scan_->has_odometry_input() &&
         SecondsSince(last_can_steady_ns_) < config_.can.silent_timeout_s;
}

void Pipeline::ReleaseWaitingFrames(bool flush) {
  if (odometry_wait_.empty()) return;
  const bool give_up = flush || !WaitsForOdometry();
  const auto covers = [this](SensorTime stamp) { return sensor_to_scan_->OdometryCovers(stamp); };
  const auto now = SteadyClock::now();
  while (give_up ? odometry_wait_.Flush(&released_) : odometry_wait_.PopReady(covers, now, &released_))
    ProjectFrame(released_);
  frames_waiting_.store(odometry_wait_.size(), std::memory_order_release);
  std::lock_guard lock(mutex_);
  odometry_wait_stats_ = odometry_wait_.stats();
}

void Pipeline::ProjectFrame(const SensorEvent& event) {
  const auto released = SteadyClock::now();
  const auto ms = [](SteadyClock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
  };
  queue_time_.Add(ms(event.popped_at - event.completed_at));
  odometry_wait_time_.Add(ms(released - event.popped_at));
  const bool made = sensor_to_scan_->AddLidarFrame(event.lidar, &projected_);
  projection_time_.Add(ms(SteadyClock::now() - released));
  if (made) ProcessScan(projected_, event.completed_at);
}

void Pipeline::ProcessEvent(SensorEvent& event) {
  const auto accept = [](TimeOrderingStage* stage, OrderCounters* counters, SensorTime stamp) {
    if (stage->Accept(stamp)) return true;
    counters->out_of_order.store(stage->stats().out_of_order, std::memory_order_relaxed);
    counters->duplicates.store(stage->stats().duplicates, std::memory_order_relaxed);
    return false;
  };
  if (event.kind == SensorEvent::Kind::kCan) {
    if (accept(&can_order_, &can_order_stats_, event.can.stamp)) sensor_to_scan_->AddCanFrame(event.can);
    ReleaseWaitingFrames(false);
    return;
  }
  if (!accept(&lidar_order_, &lidar_order_stats_, event.lidar.stamp)) return;
  if (!WaitsForOdometry()) {
    ReleaseWaitingFrames(true);  // Frames that waited go first, in order.
    ProjectFrame(event);
    return;
  }
  ReleaseWaitingFrames(false);
  odometry_wait_.Push(&event, sensor_to_scan_->OdometryNeededUntil(event.lidar), SteadyClock::now());
  frames_waiting_.store(odometry_wait_.size(), std::memory_order_release);
  ReleaseWaitingFrames(false);
}

void Pipeline::ProcessScan(const ProjectedScan& scan, SteadyClock::time_point completed_at) {
  if (localisation_) {
    LocaliseScan(scan, completed_at);
    return;
  }
  const auto t0 = SteadyClock::now();
  const std::optional<FrontEndResult> result = front_end_->AddScan(scan.scan, scan.T_odom_base);
  const auto t1 = SteadyClock::now();
  front_end_time_.Add(std::chrono::duration<double, std::milli>(t1 - t0).count());
  if (!result) return;
  if (!scan.T_odom_base) lidar_only_scans_.fetch_add(1, std::memory_order_relaxed);
  Publish(*result, scan);
  publish_time_.Add(std::chrono::duration<double, std::milli>(SteadyClock::now() - t1).count());
  AfterPublish(scan, completed_at, result->inserted);
  BackEndScan item;
  item.stamp = scan.scan.stamp;
  item.T_local_base = result->T_map_base;
  item.inserted = result->inserted;
  if (result->inserted)  // A pose-graph node, as SlamSystem::AddScan makes it.
    item.node = SlamSystem::MakeNode(scan.scan, scan.T_odom_base, *result, front_end_->options());
  back_end_.Submit(std::move(item));
}

void Pipeline::AfterPublish(const ProjectedScan& scan, SteadyClock::time_point completed_at, bool inserted) {
  latency_.Add(std::chrono::duration<double, std::milli>(SteadyClock::now() - completed_at).count());
  scans_.fetch_add(1, std::memory_order_relaxed);
  last_scan_steady_ns_.store(SteadyNs(SteadyClock::now()), std::memory_order_relaxed);
  if (scan_observer_) {
    if (const std::optional<daemon::PoseMessage> pose = LatestPose())
      scan_observer_(ScanObservation{*pose, scan.scan, inserted});
  }
}

void Pipeline::LocaliseScan(const ProjectedScan& scan, SteadyClock::time_point completed_at) {
  const auto t0 = SteadyClock::now();
  const LocalisedPose localised = localisation_->AddScan(scan.scan, scan.T_odom_base);
  const auto t1 = SteadyClock::now();
  front_end_time_.Add(std::chrono::duration<double, std::milli>(t1 - t0).count());
  if (!scan.T_odom_base) lidar_only_scans_.fetch_add(1, std::memory_order_relaxed);
  daemon::PoseMessage message;
  message.state = localised.state;
  message.match_score = localised.result.score;
  // The Localiser estimates no covariance: the "unknown" one, whatever the state (docs/PROTOCOL.md).
  message.covariance = {kUnknownVariance, 0, 0, 0, kUnknownVariance, 0, 0, 0, kUnknownVariance};
  Emit(&message, localised.result.T_global_base, localised.result.T_global_base, scan);
  publish_time_.Add(std::chrono::duration<double, std::milli>(SteadyClock::now() - t1).count());
  AfterPublish(scan, completed_at, false);
}

daemon::TrackingState Pipeline::StateFor(const FrontEndResult& result) {
  if (relocalised_pending_.exchange(false)) return daemon::TrackingState::kRelocalised;
  if (result.prediction == PredictionSource::kFirstScan) return daemon::TrackingState::kInitialising;
  return result.matched ? daemon::TrackingState::kTracking : daemon::TrackingState::kLost;
}

void Pipeline::Publish(const FrontEndResult& result, const ProjectedScan& scan) {
  daemon::PoseMessage message;
  message.state = StateFor(result);
  if (result.matched) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        message.covariance[static_cast<std::size_t>(3 * r + c)] = result.match.covariance(r, c);
    const double kept = static_cast<double>(std::max<std::size_t>(result.filter.kept, 1));
    message.match_score = std::min(1.0, static_cast<double>(result.match.points_in_map) / kept);
  } else {
    message.covariance = {kUnknownVariance, 0, 0, 0, kUnknownVariance, 0, 0, 0, kUnknownVariance};
  }
  // Map-frame pose = the back-end's latest correction × the front-end's pose (a short lock there).
  const Pose2D T_global_base = back_end_.T_global_local() * result.T_map_base;
  Pose2D T_user_map;
  {
    std::lock_guard lock(mutex_);
    T_user_map = T_user_map_;
  }
  Emit(&message, T_user_map * T_global_base, T_global_base, scan);
}

void Pipeline::Emit(daemon::PoseMessage* message, const Pose2D& T_map_base,
                    const Pose2D& T_map_base_unanchored, const ProjectedScan& scan) {
  message->sensor_stamp_ns = scan.scan.stamp.time_since_epoch().count();
  message->host_stamp_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
  message->x_m = T_map_base.x();
  message->y_m = T_map_base.y();
  message->yaw_rad = T_map_base.yaw();
  if (scan.T_odom_base) {
    const Pose2D T_map_odom = T_map_base * scan.T_odom_base->inverse();
    message->odom_x_m = T_map_odom.x();
    message->odom_y_m = T_map_odom.y();
    message->odom_yaw_rad = T_map_odom.yaw();
  }
  {
    std::lock_guard lock(mutex_);
    message->seq = ++seq_;
    latest_pose_ = *message;
    latest_T_map_base_ = T_map_base_unanchored;
    front_end_stats_ = front_end_->stats();
    sensor_to_scan_stats_ = sensor_to_scan_->stats();
    if (const can::CanDecoderStats* decoder = sensor_to_scan_->decoder_stats()) can_decoder_stats_ = *decoder;
  }
  if (pose_listener_) pose_listener_(*message);
}

bool Pipeline::Stop() {
  if (!started_.exchange(false)) return true;
  stopping_ = true;
  // 1. Stop the inputs on their own thread and wait until they are closed.
  std::promise<void> inputs_closed;
  boost::asio::post(io_, [this, &inputs_closed] {
    udp_->Stop();
    if (can_input_) can_input_->Stop();
    inputs_closed.set_value();
  });
  inputs_closed.get_future().wait();
  // 2. Drain the front-end.
  sensor_queue_.Close();
  if (front_end_thread_.joinable()) front_end_thread_.join();
  // 3. No more scans: the back-end adds what is queued and runs its final optimisation (bounded by its
  // iteration and time budget); the final save sees the result.
  back_end_.Close();
  bool saved = true;
  if (localisation_) {
    logger_->info("localisation mode: the loaded map is never written; nothing saved");
    back_end_.StopAndDrain();
  } else if (config_.state.save_on_exit) {
    std::promise<daemon::ServiceReply> reply;
    Pose2D T_user_map;
    {
      std::lock_guard lock(mutex_);
      T_user_map = T_user_map_;
    }
    back_end_.RequestSave(config_.state.final_map_name, T_user_map,
                          [&reply](daemon::ServiceReply r) { reply.set_value(std::move(r)); });
    std::future<daemon::ServiceReply> future = reply.get_future();
    const auto bound = std::chrono::duration<double>(config_.runtime.shutdown_timeout_s);
    if (future.wait_for(bound) != std::future_status::ready)
      logger_->warn("final map save takes longer than shutdown_timeout_s ({} s)",
                    config_.runtime.shutdown_timeout_s);
    back_end_.StopAndDrain();
    const daemon::ServiceReply r = future.get();
    saved = r.ok;
    if (r.ok) {
      logger_->info("map saved: {} in {}", r.details.dump(), config_.state.directory.string());
    } else {
      logger_->error("final map save failed: {}", r.error);
    }
  } else {
    back_end_.StopAndDrain();
  }
  // 4. Stop the io_context (and what runs on it).
  if (stop_hook_) stop_hook_();
  rates_->work.reset();
  io_.stop();
  if (io_thread_.joinable()) io_thread_.join();
  return saved;
}

double Pipeline::SecondsSince(const std::atomic<std::int64_t>& steady_ns) {
  const std::int64_t then = steady_ns.load(std::memory_order_relaxed);
  if (then == 0) return INFINITY;
  return static_cast<double>(SteadyNs(SteadyClock::now()) - then) * 1e-9;
}

PipelineHealth Pipeline::Health() const {
  PipelineHealth health;
  health.any_scan = scans_.load() > 0;
  health.lidar_delivering = SecondsSince(last_scan_steady_ns_) < config_.runtime.lidar_silent_timeout_s;
  health.can_delivering = SecondsSince(last_can_steady_ns_) < config_.can.silent_timeout_s;
  health.front_end_alive = SecondsSince(front_end_heartbeat_ns_) < 1.0;
  health.io_alive = SecondsSince(io_heartbeat_ns_) < 3.0;
  return health;
}

void Pipeline::UpdateRates() {
  boost::asio::post(io_, [this] { io_heartbeat_ns_.store(SteadyNs(SteadyClock::now())); });
  const auto now = SteadyClock::now();
  const double dt = std::chrono::duration<double>(now - rates_->last).count();
  if (dt <= 0.0) return;
  const std::uint64_t lidar = lidar_frames_.load(), can = can_frames_.load(), scans = scans_.load();
  lidar_rate_hz_ = static_cast<double>(lidar - rates_->lidar_frames) / dt;
  can_rate_hz_ = static_cast<double>(can - rates_->can_frames) / dt;
  pose_rate_hz_ = static_cast<double>(scans - rates_->scans) / dt;
  rates_->lidar_frames = lidar;
  rates_->can_frames = can;
  rates_->scans = scans;
  rates_->last = now;
  cpu_recent_ = rates_->cpu.Sample();
  cpu_since_start_ = rates_->cpu.SinceStart();
}

std::optional<daemon::PoseMessage> Pipeline::LatestPose() const {
  std::lock_guard lock(mutex_);
  return latest_pose_;
}

std::string Pipeline::ModeName() const {
  const PipelineHealth health = Health();
  if (!health.lidar_delivering) return health.any_scan ? "lidar_silent" : "waiting_for_lidar";
  if (!config_.can.enabled) return "lidar_only";
  return health.can_delivering ? "lidar_and_can" : "lidar_only_can_silent";
}

nlohmann::json Pipeline::Status() const {
  // Read in this order, before the queue's "pushed": processed == pushed then means that every event queued
  // so far was handled, and waiting == 0 that no frame handled is still waiting for the odometry.
  const std::uint64_t processed_before_pushed = events_processed_.load(std::memory_order_acquire);
  const std::uint64_t waiting_before_pushed = frames_waiting_.load(std::memory_order_acquire);
  nlohmann::json status;
  std::optional<daemon::PoseMessage> pose;
  FrontEndStats fe;
  robosense::RoboSenseDriverStats driver;
  SensorToScanStats projection;
  can::CanDecoderStats decoder;
  ClockMapperStats clock_stats;
  std::optional<ClockFit> clock_fit;
  {
    std::lock_guard lock(mutex_);
    clock_stats = clock_stats_;
    clock_fit = clock_fit_;
    pose = latest_pose_;
    fe = front_end_stats_;
    driver = driver_stats_;
    projection = sensor_to_scan_stats_;
    decoder = can_decoder_stats_;
  }
  status["state"] = pose ? std::string(daemon::ToString(pose->state)) : std::string("initialising");
  status["mode"] = ModeName();
  status["slam_mode"] = localisation_ ? "localisation" : "mapping";
  if (localisation_) {
    nlohmann::json localisation = localisation_->StatusJson();
    localisation["state_file"] = StateConfig::StateFileName(config_.state.load_state);
    status["localisation"] = localisation;
  }
  status["uptime_s"] = std::chrono::duration<double>(SteadyClock::now() - start_time_).count();
  status["lidar"] = {{"frames", lidar_frames_.load()},
                     {"rate_hz", lidar_rate_hz_.load()},
                     {"silent_s", SecondsSince(last_scan_steady_ns_)},
                     {"datagrams", udp_ ? udp_->stats().datagrams.load() : 0},
                     {"rejected_datagrams", DriverRejections(driver)},
                     {"msop_packets", driver.msop_packets},
                     {"packet_gaps", driver.packet_gaps},
                     {"out_of_order_frames", lidar_order_stats_.out_of_order.load()},
                     {"duplicate_frames", lidar_order_stats_.duplicates.load()}};
  status["can"] = {{"enabled", config_.can.enabled},
                   {"input", config_.can.enabled ? config_.can.can.socket.interface : std::string()},
                   {"error", can_error_},
                   {"frames", can_frames_.load()},
                   {"rate_hz", can_rate_hz_.load()},
                   {"silent_s", SecondsSince(last_can_steady_ns_)},
                   {"out_of_order_frames", can_order_stats_.out_of_order.load()},
                   {"duplicate_frames", can_order_stats_.duplicates.load()},
                   {"rejected_datagrams", can_rejected_.load()},
                   {"unknown_ids", decoder.unknown_id},
                   {"bad_length", decoder.bad_length},
                   {"imu_samples", projection.imu_samples},
                   {"wheel_samples", projection.wheel_samples},
                   {"lidar_only_scans", lidar_only_scans_.load()}};
  status["can"]["stamp_clock"] = clock_mapper_ ? "lidar" : "host";
  if (clock_mapper_) {
    nlohmann::json clock = {{"pairs_kept", clock_stats.kept},
                            {"pairs_thinned", clock_stats.thinned},
                            {"pairs_outliers", clock_stats.outliers},
                            {"pairs_rejected", clock_stats.rejected},
                            {"resets", clock_stats.resets},
                            {"mapped_frames", clock_stats.mapped},
                            {"unmapped_no_fit", clock_stats.unmapped_no_fit},
                            {"unmapped_stale", clock_stats.unmapped_stale},
                            {"held_until_fit", can_held_.load()},
                            {"dropped_before_fit", can_dropped_before_fit_.load()},
                            {"clamped_to_receive_order", can_clock_clamped_.load()}};
    if (clock_fit) {
      clock["rate"] = clock_fit->rate;
      clock["offset_s"] = ToSeconds(clock_fit->target_ref - clock_fit->source_ref) + clock_fit->offset_s;
    }
    status["can"]["clock"] = clock;
  }
  OdometryWaitStats wait;
  {
    std::lock_guard lock(mutex_);
    wait = odometry_wait_stats_;
  }
  status["projection"] = {{"frames", projection.frames},
                          {"scans", projection.scans},
                          {"sparse_frames", projection.sparse_frames},
                          {"deskewed_scans", projection.deskewed_scans},
                          {"scans_without_odometry", projection.scans_without_odometry},
                          {"extrapolated_poses", projection.extrapolated_poses},
                          {"odometry_wait",
                           {{"frames", wait.frames},
                            {"released_covered", wait.released_covered},
                            {"released_timeout", wait.released_timeout},
                            {"released_overflow", wait.released_overflow},
                            {"released_flush", wait.released_flush}}}};
  const auto queue = [](const QueueCounters& c, std::size_t capacity) {
    return nlohmann::json{{"capacity", capacity},
                          {"pushed", c.pushed.load()},
                          {"dropped", c.dropped.load()},
                          {"high_water", c.high_water.load()}};
  };
  nlohmann::json sensor_queue = queue(sensor_queue_.counters(), sensor_queue_.capacity());
  sensor_queue["processed"] = processed_before_pushed;
  sensor_queue["frames_waiting_for_odometry"] = waiting_before_pushed;
  status["queues"] = {{"sensor", sensor_queue},
                      {"back_end", queue(back_end_.queue_counters(),
                                         static_cast<std::size_t>(config_.runtime.back_end_queue_capacity))}};
  const LatencySummary latency = latency_.Summary();
  const LatencySummary fe_time = front_end_time_.Summary();
  status["front_end"] = {{"scans", fe.scans},
                         {"inserted", fe.inserted},
                         {"matches_rejected", fe.matches_rejected},
                         {"long_steps_lost", fe.long_steps_lost},
                         {"long_steps_recovered", fe.long_steps_recovered},
                         {"pose_rate_hz", pose_rate_hz_.load()},
                         {"match_ms_p50", fe_time.p50_ms},
                         {"match_ms_p99", fe_time.p99_ms}};
  status["latency"] = {{"description", "datagram completing a LiDAR frame -> its pose published"},
                       {"samples", latency.count},
                       {"p50_ms", latency.p50_ms},
                       {"p99_ms", latency.p99_ms},
                       {"max_ms", latency.max_ms}};
  const auto part = [](const LatencyRecorder& recorder) {
    const LatencySummary summary = recorder.Summary();
    return nlohmann::json{{"p50", summary.p50_ms}, {"p99", summary.p99_ms}, {"max", summary.max_ms}};
  };
  status["latency"]["breakdown_ms"] = {{"queue", part(queue_time_)},
                                       {"odometry_wait", part(odometry_wait_time_)},
                                       {"projection", part(projection_time_)},
                                       {"match", part(front_end_time_)},
                                       {"publish", part(publish_time_)}};
  const BackEndStats& be = back_end_.stats();
  const Pose2D T_map_local = back_end_.T_global_local();
  status["back_end"] = {
      {"nodes", be.nodes.load()},
      {"submaps", be.submaps.load()},
      {"finished_submaps", be.finished_submaps.load()},
      {"recent_scans_kept", be.recent_scans_kept.load()},
      {"poses", be.poses.load()},
      {"loop_closures",
       {{"tried", be.loop_closures_tried.load()},
        {"accepted", be.loop_closures_accepted.load()},
        {"rejected", be.loop_closures_rejected.load()}}},
      {"appearance",
       {{"queries", be.appearance_queries.load()},
        {"proposals", be.appearance_proposals.load()},
        {"closures", be.appearance_closures.load()}}},
      {"optimizations", be.optimizations.load()},
      {"loop_closure_searches_skipped", be.searches_skipped.load()},
      {"optimization_s_total", be.optimization_s_total.load()},
      {"work_ms_last", be.work_ms_last.load()},
      {"work_ms_max", be.work_ms_max.load()},
      {"final_optimization_done", be.finished.load()},
      {"T_map_local", {{"x", T_map_local.x()}, {"y", T_map_local.y()}, {"yaw", T_map_local.yaw()}}},
      {"maps_saved", be.maps_saved.load()},
      {"save_failures", be.save_failures.load()},
      {"last_save_ms", be.last_save_ms.load()},
      {"thread_nice", be.nice.load()}};
  status["cpu"] = {{"recent_fraction_of_one_core", cpu_recent_.load()},
                   {"since_start_fraction_of_one_core", cpu_since_start_.load()}};
  status["log_messages_suppressed"] = input_errors_.suppressed_total();
  for (const auto& [key, provider] : status_sections_) status[key] = provider();
  return status;
}

std::string Pipeline::StatusLine() const {
  const nlohmann::json s = Status();
  char line[512];
  std::snprintf(line, sizeof(line),
                "%s, %s: lidar %.1f Hz, can %.0f Hz, poses %.1f Hz, drops sensor %llu back-end %llu, "
                "latency p50 %.2f ms p99 %.2f ms, cpu %.1f%%",
                s["state"].get<std::string>().c_str(), s["mode"].get<std::string>().c_str(),
                s["lidar"]["rate_hz"].get<double>(), s["can"]["rate_hz"].get<double>(),
                s["front_end"]["pose_rate_hz"].get<double>(),
                static_cast<unsigned long long>(s["queues"]["sensor"]["dropped"].get<std::uint64_t>()),
                static_cast<unsigned long long>(s["queues"]["back_end"]["dropped"].get<std::uint64_t>()),
                s["latency"]["p50_ms"].get<double>(), s["latency"]["p99_ms"].get<double>(),
                100.0 * s["cpu"]["recent_fraction_of_one_core"].get<double>());
  return line;
}

void Pipeline::SaveMap(const std::string& name, daemon::ReplyCallback done) {
  if (localisation_) {
    done(daemon::ServiceReply{
        false,
        "save_map refused: localisation mode, the loaded map (state.load_state) is never written",
        {}});
    return;
  }
  Pose2D T_user_map;
  {
    std::lock_guard lock(mutex_);
    T_user_map = T_user_map_;
  }
  back_end_.RequestSave(name, T_user_map, std::move(done));
}

void Pipeline::Relocalise(daemon::ReplyCallback done) {
  if (!localisation_) {
    done(daemon::ServiceReply{
        false, "relocalisation not available: no saved map loaded (state.load_state)", {}});
    return;
  }
  localisation_->RequestRelocalise();
  done(daemon::ServiceReply{true, "", {{"accepted", true}}});
}

void Pipeline::SetPose(double x_m, double y_m, double yaw_rad, daemon::ReplyCallback done) {
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(yaw_rad)) {
    done(daemon::ServiceReply{false, "set_pose: x, y and yaw must be finite numbers", {}});
    return;
  }
  if (localisation_) {  // A prior for the Localiser, in the loaded map's frame.
    localisation_->RequestSetPose(Pose2D(x_m, y_m, yaw_rad));
    done(daemon::ServiceReply{true, "", {{"x", x_m}, {"y", y_m}, {"yaw", yaw_rad}}});
    return;
  }
  {
    std::lock_guard lock(mutex_);
    if (!latest_T_map_base_) {
      done(daemon::ServiceReply{false, "set_pose: no pose yet (waiting for the first LiDAR scan)", {}});
      return;
    }
    // Re-anchors the map frame so that the latest pose becomes (x, y, yaw); later poses and saved maps
    // follow.
    T_user_map_ = Pose2D(x_m, y_m, yaw_rad) * latest_T_map_base_->inverse();
  }
  relocalised_pending_ = true;
  done(daemon::ServiceReply{true, "", {{"x", x_m}, {"y", y_m}, {"yaw", yaw_rad}}});
}

}  // namespace wsdf::runtime
