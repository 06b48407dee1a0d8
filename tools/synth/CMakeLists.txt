find_package(CLI11 REQUIRED)
add_library(wsdf_synth STATIC
  can_recording_synthesiser.cc
  carmen_motion_profile.cc
  recording_synthesis.cc
  ring_return_model.cc
  rs16_recording_synthesiser.cc
)
target_link_libraries(wsdf_synth PUBLIC wsdf_daemon_lib wsdf_drivers wsdf_core)
wsdf_target_options(wsdf_synth)

add_executable(wsdf-synth-recording synth_main.cc)
target_link_libraries(wsdf-synth-recording PRIVATE wsdf_synth CLI11::CLI11)
wsdf_target_options(wsdf-synth-recording)
wsdf_install_program(wsdf-synth-recording)
