# wsdf_daemon_lib: what the daemon owns — files, config loading, threads, sockets, systemd. The tools link
# it for the same file writers the daemon uses.
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)

add_library(wsdf_daemon_lib STATIC)
target_sources(wsdf_daemon_lib PRIVATE
  atomic_file_writer.cc
  front_end_config.cc
  localisation_config.cc
  slam_config.cc
  map_writer.cc
  yaml_fields.cc
)
target_include_directories(wsdf_daemon_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wsdf_daemon_lib PUBLIC wsdf_core wsdf_relocalisation wsdf_drivers PNG::PNG yaml-cpp spdlog::spdlog)
wsdf_target_options(wsdf_daemon_lib)
wsdf_add_subdirectories()
