find_package(CLI11 REQUIRED)
add_library(wsdf_ctl_lib STATIC ctl_command.cc pose_client.cc)
target_link_libraries(wsdf_ctl_lib PUBLIC wsdf_daemon_lib)
target_include_directories(wsdf_ctl_lib PUBLIC ${PROJECT_SOURCE_DIR})
wsdf_target_options(wsdf_ctl_lib)

add_executable(wsdf-ctl ctl_main.cc)
target_link_libraries(wsdf-ctl PRIVATE wsdf_ctl_lib CLI11::CLI11)
wsdf_target_options(wsdf-ctl)
