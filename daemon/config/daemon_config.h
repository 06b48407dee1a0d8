#pragma once

#include <filesystem>
#include <string>

#include "core/common/clock_mapper.h"
#include "core/front_end/front_end.h"
#include "core/slam/slam_system.h"
#include "daemon/config/can_config.h"
#include "daemon/live_view/live_view_options.h"
#include "daemon/localisation_config.h"
#include "daemon/runtime/sensor_to_scan_options.h"
#include "daemon/server/pose_server_options.h"
#include "drivers/robosense/robosense_driver.h"
#include "drivers/robosense/udp_packet_source.h"

namespace wsdf {

/// Where the CAN odometry comes from.
struct CanInputConfig {
  /// false: LiDAR only (no de-skew, no odometry prediction).
  bool enabled = true;
  /// The CAN configuration file (config/can/*.yaml schema); relative paths are relative to the daemon's
  /// configuration file.
  std::filesystem::path config_file = "can/example.yaml";
  /// Overrides the CAN file's socket.interface when not empty: `can0`, `vcan0`, ... or `unix:PATH`, the
  /// test-only input (an AF_UNIX datagram socket bound at PATH receiving can_frame / canfd_frame images).
  std::string interface;
  /// No CAN frame for this long: the daemon runs LiDAR-only (status says so) until frames come back, s.
  double silent_timeout_s = 1.0;
  /// Which clock stamps CAN frames (they carry no time of their own; the host stamps them on receipt).
  enum class StampClock {
    kHost,   ///< The host's receive time (CLOCK_REALTIME), as the LiDAR's `time_source: host`.
    kLidar,  ///< The receive time mapped into the LiDAR's packet clock (needs lidar.time_source: packet).
  };
  StampClock stamp_clock = StampClock::kHost;
  /// stamp_clock lidar: the running fit of LiDAR packet stamps against their host receive times.
  ClockMapperOptions clock_fit;
  /// The loaded CAN configuration (from config_file, with `interface` applied).
  CanConfig can;
};

/// Threads, queues and supervision.
struct RuntimeConfig {
  /// Sensor events (LiDAR frames, CAN frames) queued for the front-end; full: the oldest is dropped. CAN
  /// frames dominate (~360/s for config/can/example.yaml): 2048 holds ~1.5 s of a 10 Hz RS-16 + CAN at 1x.
  int sensor_queue_capacity = 2048;
  /// Scans queued for the back-end; full: the oldest is dropped.
  int back_end_queue_capacity = 4096;
  /// SCHED_FIFO priority of the front-end thread, 1..99; 0 = normal scheduling.
  int front_end_priority = 50;
  /// Nice value of the back-end worker thread, 0..19 (0 = the process's): its loop-closure searches yield
  /// the CPU to the front-end and io threads when the cores are busy.
  int back_end_nice = 10;
  /// Threads for the back-end's loop-closure searches, the back-end thread included (1: it alone).
  int back_end_threads = 2;
  /// mlockall(MCL_CURRENT | MCL_FUTURE) at start (when permitted).
  bool lock_memory = true;
  /// A status line is logged this often, seconds.
  double status_interval_s = 60.0;
  /// No LiDAR frame for this long: reported as silent (status, log) and the watchdog is no longer fed, s.
  double lidar_silent_timeout_s = 2.0;
  /// The LiDAR must deliver within this long after start, else the daemon reports it and waits on, s.
  double startup_timeout_s = 30.0;
  /// Bound on the final work at shutdown (draining the queues and saving the map), seconds.
  double shutdown_timeout_s = 20.0;
  /// Limit on logged messages about bad external input, per category and window.
  int log_burst = 5;
  double log_window_s = 10.0;
};

/// Where the daemon keeps its state.
struct StateConfig {
  /// Maps and trajectories are written here only (systemd StateDirectory=wsdf-slam).
  std::filesystem::path directory = "/var/lib/wsdf-slam";
  /// Name of the map saved at shutdown ([A-Za-z0-9_-]{1,64}): <name>.pgm/.yaml/.png and <name>.tum.
  std::string final_map_name = "last";
  /// Save the map at shutdown.
  bool save_on_exit = true;
  /// Every map save (shutdown, save_map) also writes the whole SLAM state as <name>.wsdfstate: the file a
  /// restart loads with `load_state`.
  bool save_state = true;
  /// Not empty: at start, load <load_state>.wsdfstate from `directory` (a name, never a path) and run in
  /// localisation mode against it (the map is never written). A missing or bad file is an error before
  /// READY (exit code 2).
  std::string load_state;
  /// Localisation mode: the bag-of-words vocabulary (core/relocalisation/) with which a lost or not yet
  /// localised robot relocalises by appearance over the whole map (a lookup, RANSAC and one small
  /// branch-and-bound window per candidate; docs/BENCHMARKS.md §13). Empty: branch and bound over the submaps
  /// near the last good pose, or over every submap at start (seconds on a large map). Relative paths are
  /// relative to the config file. Mapping mode with `save_state`: every saved state also carries each
  /// submap's description in this vocabulary (features and bag of words), which localisation mode with the
  /// same vocabulary loads instead of describing every submap again.
  std::filesystem::path relocalisation_vocabulary;
  /// Mapping mode: with a vocabulary, every finished submap is also looked up by appearance among the older
  /// ones and a proposed place is searched by the back-end like a loop-closure candidate
  /// (BowLoopClosureProposer; docs/BENCHMARKS.md §9.10: finds closures beyond the search distance, ~37 ms per
  /// finished submap on the back-end thread). Empty (the default): off. Relative paths are relative to the
  /// config file.
  std::filesystem::path loop_closure_vocabulary;

  /// The file a save under `name` writes the state to, and the file `load_state` names.
  static std::string StateFileName(const std::string& name) { return name + ".wsdfstate"; }
};

/// The whole configuration of wsdf-slamd (config/wsdf-slamd.yaml documents every key). Value type.
struct DaemonConfig {
  StateConfig state;
  robosense::RoboSenseDriverOptions lidar;
  UdpSourceOptions udp;
  runtime::SensorToScanOptions projection;
  CanInputConfig can;
  FrontEndOptions front_end;
  /// The `slam` section: submaps and the back-end (its `front_end` member is unused: the section above).
  SlamSystemOptions slam;
  /// The `localisation` section: tracking and relocalisation in localisation mode (`state.load_state`).
  LocalisationConfig localisation;
  daemon::PoseServerOptions pose_server;
  daemon::LiveViewOptions live_view;
  RuntimeConfig runtime;
};

}  // namespace wsdf
