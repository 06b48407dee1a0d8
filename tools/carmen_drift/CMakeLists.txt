find_package(CLI11 REQUIRED)
add_library(wsdf_carmen_drift STATIC odometry_drift.cc drift_carmen_log.cc)
target_link_libraries(wsdf_carmen_drift PUBLIC wsdf_core wsdf_drivers)
wsdf_target_options(wsdf_carmen_drift)

add_executable(wsdf-carmen-drift carmen_drift_main.cc)
target_link_libraries(wsdf-carmen-drift PRIVATE wsdf_carmen_drift wsdf_daemon_lib CLI11::CLI11)
wsdf_target_options(wsdf-carmen-drift)
wsdf_install_program(wsdf-carmen-drift)
