find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(wsdf_replay STATIC
  can_frame_sender.cc
  replay_clock.cc
  replay_session.cc
  replay_time_map.cc
  udp_datagram_sender.cc
)
target_link_libraries(wsdf_replay PUBLIC wsdf_daemon_lib wsdf_drivers wsdf_core nlohmann_json::nlohmann_json)
wsdf_target_options(wsdf_replay)

add_executable(wsdf-replay replay_main.cc)
target_link_libraries(wsdf-replay PRIVATE wsdf_replay CLI11::CLI11)
wsdf_target_options(wsdf-replay)
wsdf_install_program(wsdf-replay)

add_executable(wsdf-retime-tum retime_tum_main.cc)
target_link_libraries(wsdf-retime-tum PRIVATE wsdf_replay CLI11::CLI11)
wsdf_target_options(wsdf-retime-tum)
wsdf_install_program(wsdf-retime-tum)
