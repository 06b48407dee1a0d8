find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(wsdf_offline_runner STATIC offline_runner.cc progress_bar.cc slam_offline_runner.cc)
target_link_libraries(wsdf_offline_runner PUBLIC wsdf_core wsdf_drivers nlohmann_json::nlohmann_json)
wsdf_target_options(wsdf_offline_runner)

add_executable(wsdf-offline offline_main.cc)
target_link_libraries(wsdf-offline PRIVATE wsdf_offline_runner wsdf_daemon_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
wsdf_target_options(wsdf-offline)
