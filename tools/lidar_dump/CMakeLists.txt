find_package(CLI11 REQUIRED)
add_executable(wsdf-lidar-dump lidar_dump_main.cc)
target_link_libraries(wsdf-lidar-dump PRIVATE wsdf_drivers CLI11::CLI11)
wsdf_target_options(wsdf-lidar-dump)
