# wsdf_runtime_lib: the daemon's runtime — sensor-to-scan stage, queues, threads, pipeline, systemd, logs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_library(wsdf_runtime_lib STATIC)
target_sources(wsdf_runtime_lib PRIVATE
  back_end_worker.cc
  can_input.cc
  daemon_logging.cc
  latency_recorder.cc
  localisation_mode.cc
  odometry_wait_buffer.cc
  pipeline.cc
  process_cpu_meter.cc
  rate_limited_logger.cc
  realtime_setup.cc
  supervisor.cc
  sensor_to_scan.cc
  systemd_notifier.cc
  time_ordering_stage.cc
  worker_pool.cc
)
target_include_directories(wsdf_runtime_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wsdf_runtime_lib PUBLIC wsdf_daemon_lib wsdf_vocabulary_file wsdf_core wsdf_relocalisation wsdf_drivers PkgConfig::SYSTEMD
                      Threads::Threads)
wsdf_target_options(wsdf_runtime_lib)
