# The pose server: what clients see of the daemon (pose socket, protocol).
find_package(nlohmann_json REQUIRED)
target_sources(wsdf_daemon_lib PRIVATE
  pose_json.cc
  pose_message.cc
  pose_request_handler.cc
  pose_server.cc
  pose_server_counters.cc
  pose_server_options.cc
  pose_server_options_loader.cc
  pose_session.cc
)
# The release in the VERSION banner.
target_compile_definitions(wsdf_daemon_lib PRIVATE WSDF_RELEASE="${PROJECT_VERSION}")
target_link_libraries(wsdf_daemon_lib PUBLIC nlohmann_json::nlohmann_json)
