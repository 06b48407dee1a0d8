# The pose server: what clients see of the daemon (pose socket, protocol).
find_package(nlohmann_json REQUIRED)
target_sources(wsdf_daemon_lib PRIVATE
  pose_message.cc
  pose_server_options.cc
  pose_server_options_loader.cc
)
target_link_libraries(wsdf_daemon_lib PUBLIC nlohmann_json::nlohmann_json)
