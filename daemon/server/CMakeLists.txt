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
set_source_files_properties(pose_request_handler.cc PROPERTIES
  COMPILE_DEFINITIONS WSDF_RELEASE="${PROJECT_VERSION}")
target_link_libraries(wsdf_daemon_lib PUBLIC nlohmann_json::nlohmann_json)
