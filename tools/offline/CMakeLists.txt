find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(wsdf_offline_runner STATIC localisation_offline_runner.cc offline_runner.cc pcap_input.cc progress_bar.cc
            slam_offline_runner.cc)
add_library(wsdf_localise_command STATIC localise_command.cc)
target_link_libraries(wsdf_localise_command PUBLIC wsdf_offline_runner wsdf_daemon_lib wsdf_vocabulary_file wsdf_relocalisation CLI11::CLI11)
wsdf_target_options(wsdf_localise_command)
target_link_libraries(wsdf_offline_runner PUBLIC wsdf_core wsdf_drivers wsdf_runtime_lib nlohmann_json::nlohmann_json)
wsdf_target_options(wsdf_offline_runner)

add_executable(wsdf-offline offline_main.cc)
target_link_libraries(wsdf-offline PRIVATE wsdf_localise_command wsdf_offline_runner wsdf_daemon_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
wsdf_target_options(wsdf-offline)
wsdf_install_program(wsdf-offline)
