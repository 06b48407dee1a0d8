find_package(CLI11 REQUIRED)
add_executable(wsdf-carmen2tum carmen2tum_main.cc)
target_link_libraries(wsdf-carmen2tum PRIVATE wsdf_daemon_lib wsdf_drivers CLI11::CLI11)
wsdf_target_options(wsdf-carmen2tum)
