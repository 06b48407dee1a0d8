wsdf_add_gtest(NAME daemon_runtime_tests
  SOURCES
    sensor_to_scan_test.cc
  LIBS wsdf_runtime_lib wsdf_synth)
target_compile_definitions(daemon_runtime_tests PRIVATE WSDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
