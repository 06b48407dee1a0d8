# wsdf-slamd configuration (loaded by daemon/config/daemon_config_loader). Every key is optional; the values
# below are the defaults. Units are in the key names; angles are degrees. Unknown keys and out-of-range
# values are errors naming the key path, reported before any socket is opened (`wsdf-slamd --check-config`).

state:
  directory: /var/lib/wsdf-slam  # maps and trajectories go here only (systemd StateDirectory=wsdf-slam)
  final_map_name: last           # saved at SIGTERM/SIGINT as last.pgm/.yaml/.png, last.tum (and last.wsdfstate)
  save_on_exit: true
  save_state: true               # every save (SIGTERM, save_map NAME) also writes NAME.wsdfstate: the whole
                                 # SLAM state (submaps, pose graph), atomically; what load_state reads
  load_state: ""                 # a map NAME (never a path): load NAME.wsdfstate from `directory` at start
                                 # and run in localisation mode (the map is never written; save_map refused);
                                 # a missing/bad file stops the daemon before READY (exit 1). "" = map afresh.
                                 # Also `wsdf-slamd --load-state NAME`.
  relocalisation_vocabulary: vocabulary/wsdf-orb-k10d3.voc  # localisation mode: a lost (or not yet
                                 # localised) robot relocalises by appearance over the whole map with this
                                 # bag-of-words vocabulary (relative to this file; config/vocabulary/README.md
                                 # says how it was trained). "" = branch and bound over the submaps instead.
                                 # Mapping mode: saved states carry each submap's description in it.
  loop_closure_vocabulary: ""    # mapping mode: with a vocabulary, every finished submap is also looked up
                                 # by appearance among the older ones, and a proposed place is searched by
                                 # the back-end like any loop-closure candidate (~37 ms per finished submap on
                                 # the back-end thread; docs/BENCHMARKS.md §9.10). "" = off.

lidar:                           # RoboSense LiDAR over UDP
  model: rs16                    # rs16 | helios16p
  bind_address: 0.0.0.0          # local address of the MSOP/DIFOP sockets
  msop_port: 6699                # point packets (0 = any free port, tests only)
  difop_port: 7788               # device info packets
  receive_buffer_bytes: 4194304  # SO_RCVBUF request (capped by net.core.rmem_max)
  multicast_group: ""            # IPv4 group to join; "" = unicast/broadcast
  data_timeout_s: 1.0            # UDP source reports a timeout after this long without MSOP
  time_source: host              # host (receive time; unsynchronised LiDARs) | packet (PTP/GPS-synchronised)
  split_azimuth_deg: 0.0         # frames start where the azimuth crosses this angle, [0, 360)
  min_range_m: 0.0               # 0 = the model's valid range
  max_range_m: 0.0
  calibration_file: ""           # optional angle file; "" = DIFOP angles

projection:                      # 3D frame -> planar scan in the base frame (core/scan_projection)
  mode: height_band              # height_band | ring_selection
  rings: [7, 8]                  # ring_selection: the RS-16's -1 deg and +1 deg lasers
  z_min_m: 0.2                   # height_band: lowest point kept, metres above the ground (base frame)
  z_max_m: 2.0                   # height_band: highest point kept
  beams: 1800                    # angular bins over 360 deg (0.2 deg)
  min_range_m: 0.4               # horizontal range limits from the base origin
  max_range_m: 100.0
  # T_base_sensor; z_m is not the default (0): measure your mount
  mount: {x_m: 0.0, y_m: 0.0, z_m: 0.5, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
  deskew:
    drop_points_without_pose: false  # points without an odometry pose: false = kept as measured
    pose_sample_interval_s: 0.001    # odometry queried at most this often across a sweep
  max_extrapolation_s: 0.05      # odometry extrapolated at most this far past the newest wheel sample
  odometry_slack_s: 0.012        # a frame is projected once the newest wheel sample is this close to its
                                 # last point, the rest extrapolated (1x p99 latency 15.6 -> 6.0 ms against
                                 # 0, accuracy as good or better, docs/BENCHMARKS.md 8.10); 0 = wait for a
                                 # sample past the last point (up to one 100 Hz period); at most
                                 # max_extrapolation_s
  min_binned_points: 100         # sparser frames (the partial first one) are dropped, counted

can:                             # IMU + wheel odometry over SocketCAN
  enabled: true                  # false = LiDAR only
  config_file: can/example.yaml  # message map and odometry model; relative to this file
  interface: ""                  # overrides socket.interface of config_file: can0, vcan0, ... or
                                 # unix:PATH = TEST-ONLY input, an AF_UNIX datagram socket bound at PATH that
                                 # receives 16-byte can_frame / 72-byte canfd_frame images (wsdf-replay)
  silent_timeout_s: 1.0          # no CAN frame for this long: LiDAR-only until frames come back
  stamp_clock: host              # CAN frames carry no time; the host stamps them on receipt (kernel
                                 # CLOCK_REALTIME). host = use that stamp (with lidar.time_source: host).
                                 # lidar = map it into the LiDAR's packet clock through a running fit of
                                 # MSOP packet stamps against their receive times (offset + rate); needs
                                 # lidar.time_source: packet. For a PTP/GPS-synchronised LiDAR with an
                                 # unsynchronised host, and for replays at N x (the fitted rate is N, so the
                                 # odometry integrates in the log's time). CAN frames before the fit holds,
                                 # or with the LiDAR silent longer than max_extrapolation_s, are dropped and
                                 # counted (status: can.clock). wsdf-offline --pcap --candump takes the
                                 # candump stamps as they are (a log written in the LiDAR's clock).
  clock_fit:                     # stamp_clock lidar only
    window_s: 10.0               # packet pairs of the last window_s seconds (host clock) make the fit
    min_span_s: 0.5              # no mapping until the pairs span this long (and there are 20 of them)
    jump_threshold_s: 0.25       # 3 pairs in a row this far off the line: the LiDAR clock jumped, re-fit
    max_extrapolation_s: 1.0     # no mapping this long after the newest packet (LiDAR silent)

front_end:                       # the same section as config/wsdf.yaml (daemon/front_end_config); the
  kind: wsdf-lm                  # scans are in the base frame, so sensor_pose must stay zero here
  use_odometry: true

slam:                            # the same section as config/wsdf.yaml (daemon/slam_config): submaps, the
  scans_per_submap: 120          # pose graph's constraint weights, loop closure's search and budget

localisation:                    # the same section as config/wsdf.yaml (daemon/localisation_config): tracking
  lost_after_scans: 3            # and relocalisation in localisation mode (state.load_state)

pose_server:                     # daemon/server (docs/PROTOCOL.md)
  unix_socket_path: /run/wsdf-slamd/pose.sock   # systemd RuntimeDirectory=wsdf-slamd
  unix_socket_mode: "0660"
  tcp_enabled: true
  tcp_bind_address: 127.0.0.1    # loopback; another address only when set here
  tcp_port: 7447
  max_clients: 128
  max_request_line_bytes: 4096
  max_client_buffer_bytes: 262144
  max_subscribe_rate_hz: 100.0

live_view:                       # daemon/live_view: Foxglove WebSocket + the map page (docs/PROTOCOL.md, "Live view")
  enabled: false                 # on: open http://127.0.0.1:8765/ or Foxglove "ws://127.0.0.1:8765"
  bind_address: 127.0.0.1        # loopback; another address only when set here (no authentication)
  port: 8765                     # HTTP page and WebSocket on the same port
  max_clients: 16                # more are refused (connection closed)
  max_client_queue_bytes: 1048576  # control messages queued per client; over it the client is dropped
  map_period_s: 1.0              # the map (foxglove.Grid) at most this often, when it changed
  map_resolution_m: 0.1          # live map cell size (a hit count picture, not the saved map)
  map_max_cells: 2000            # cells per side around the first pose (200 m at 0.1 m)
  max_trajectory_poses: 5000     # trajectory channel; past it every second pose is dropped
  status_period_s: 1.0           # the /status channel

runtime:
  sensor_queue_capacity: 2048    # LiDAR + CAN events to the front-end (~1.5 s at 1x); full: oldest dropped
  back_end_queue_capacity: 4096  # scans to the back-end; full: oldest dropped (counted)
  back_end_nice: 10              # nice value of the back-end thread, 0..19 (0 = as the process): its loop
                                 # closures yield the CPU to the front-end under contention (latency)
  back_end_threads: 2            # threads for the back-end's loop-closure searches (its own included; 1 = it alone)
  front_end_priority: 50         # SCHED_FIFO priority of the front-end thread, 1..99; 0 = normal
  lock_memory: true              # mlockall when permitted (LimitMEMLOCK=infinity)
  status_interval_s: 60.0        # a status line in the log this often
  lidar_silent_timeout_s: 2.0    # no LiDAR frame for this long: reported, the watchdog is no longer fed
  startup_timeout_s: 30.0        # READY=1 waits for the first scan; after this long a warning is logged
  shutdown_timeout_s: 20.0       # bound on draining and the final map save
  log_burst: 5                   # bad-input messages per category and window; the rest are counted
  log_window_s: 10.0
