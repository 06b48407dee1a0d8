wsdf_add_gtest(NAME daemon_tests
  SOURCES
    atomic_file_writer_test.cc
    front_end_config_test.cc
    localisation_config_test.cc
    slam_config_test.cc
    map_writer_test.cc
    yaml_fields_test.cc
  LIBS wsdf_daemon_lib)
target_compile_definitions(daemon_tests PRIVATE WSDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wsdf_add_subdirectories()
