# wsdf_runtime_lib: the daemon's runtime — sensor-to-scan stage, queues, threads, pipeline, systemd, logs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_library(wsdf_runtime_lib STATIC)
target_sources(wsdf_runtime_lib PRIVATE
  sensor_to_scan.cc
)
target_include_directories(wsdf_runtime_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wsdf_runtime_lib PUBLIC wsdf_daemon_lib wsdf_core wsdf_drivers PkgConfig::SYSTEMD
                      Threads::Threads)
wsdf_target_options(wsdf_runtime_lib)
