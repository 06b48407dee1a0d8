#include "daemon/runtime/supervisor.h"

#include <signal.h>

#include <chrono>
#include <ctime>
#include <string>

namespace wsdf::runtime {
namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr auto kTick = std::chrono::milliseconds(100);
constexpr auto kRateInterval = std::chrono::seconds(1);
constexpr auto kNotifyStatusInterval = std::chrono::seconds(5);

sigset_t TerminationSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  return set;
}

/// Waits up to one tick for SIGTERM/SIGINT; the signal number or 0.
int WaitForSignal() {
  const sigset_t set = TerminationSignals();
  timespec timeout{0, std::chrono::duration_cast<std::chrono::nanoseconds>(kTick).count()};
  const int signal = sigtimedwait(&set, nullptr, &timeout);
  return signal > 0 ? signal : 0;
}

}  // namespace

void Supervisor::BlockTerminationSignals() {
  const sigset_t set = TerminationSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

Supervisor::Supervisor(const RuntimeConfig& config, Pipeline* pipeline,
                       std::shared_ptr<spdlog::logger> logger)
    : config_(config), pipeline_(pipeline), logger_(std::move(logger)) {}

int Supervisor::Run() {
  const auto start = SteadyClock::now();
  const auto status_interval = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(config_.status_interval_s));
  const auto startup_timeout = std::chrono::duration<double>(config_.startup_timeout_s);
  const std::optional<std::chrono::microseconds> watchdog = notifier_.watchdog_interval();
  auto next_rates = start + kRateInterval, next_status = start + status_interval, next_notify_status = start,
       next_watchdog = start;
  bool ready = false, startup_warned = false;
  std::string mode;
  notifier_.Status("starting: waiting for the LiDAR");
  int signal = 0;
  while ((signal = WaitForSignal()) == 0) {
    const auto now = SteadyClock::now();
    if (now >= next_rates) {
      pipeline_->UpdateRates();
      next_rates += kRateInterval;
    }
    const PipelineHealth health = pipeline_->Health();
    if (!ready && health.any_scan) {
      ready = true;
      notifier_.Ready();
      logger_->info("ready: the first scan has a pose");
    }
    if (!ready && !startup_warned && now - start > startup_timeout) {
      startup_warned = true;
      logger_->warn("no LiDAR scan {} s after start; check lidar.msop_port and the network",
                    config_.startup_timeout_s);
    }
    const nlohmann::json status = pipeline_->Status();
    const std::string new_mode = status["mode"].get<std::string>();
    if (new_mode != mode) {
      if (!mode.empty()) logger_->warn("mode: {} -> {}", mode, new_mode);
      mode = new_mode;
      next_notify_status = now;
    }
    if (watchdog && health.front_end_alive && health.io_alive && now >= next_watchdog) {
      notifier_.Watchdog();
      next_watchdog = now + *watchdog;
    }
    if (now >= next_notify_status) {
      notifier_.Status(pipeline_->StatusLine());
      next_notify_status = now + kNotifyStatusInterval;
    }
    if (now >= next_status) {
      logger_->info("status: {}", pipeline_->StatusLine());
      next_status += status_interval;
    }
  }
  logger_->info("{} received: stopping", signal == SIGINT ? "SIGINT" : "SIGTERM");
  notifier_.Stopping();
  notifier_.Status("stopping: draining and saving the map");
  logger_->info("status: {}", pipeline_->StatusLine());
  const bool saved = pipeline_->Stop();
  logger_->info("stopped");
  return saved ? 0 : 1;
}

}  // namespace wsdf::runtime
