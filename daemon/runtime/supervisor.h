#pragma once

#include <memory>

#include <spdlog/logger.h>

#include "daemon/config/daemon_config.h"
#include "daemon/runtime/pipeline.h"
#include "daemon/runtime/systemd_notifier.h"

namespace wsdf::runtime {

/// The daemon's main loop on the main thread: waits for SIGTERM/SIGINT (which the caller has blocked in
/// every thread, see BlockTerminationSignals), updates the rates each second, sends READY=1 once the
/// first scan made a pose, WATCHDOG=1 every half of WATCHDOG_USEC only while the pipeline's threads are
/// alive, STATUS= lines, logs a status line every status_interval_s and every change of mode (LiDAR
/// silent, CAN silent → LiDAR-only), then STOPPING=1 and the pipeline's orderly stop.
class Supervisor {
 public:
  Supervisor(const RuntimeConfig& config, Pipeline* pipeline, std::shared_ptr<spdlog::logger> logger);

  /// Runs until a termination signal; then stops the pipeline. Returns the process exit code.
  int Run();

  /// Blocks SIGTERM and SIGINT in the calling thread (call before any thread starts; threads inherit it).
  static void BlockTerminationSignals();

 private:
  RuntimeConfig config_;
  Pipeline* pipeline_;
  std::shared_ptr<spdlog::logger> logger_;
  SystemdNotifier notifier_;
};

}  // namespace wsdf::runtime
