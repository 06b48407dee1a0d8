add_library(wsdf_runtime_test_util STATIC loopback_sender.cc test_recording.cc)
target_link_libraries(wsdf_runtime_test_util PUBLIC wsdf_synth wsdf_drivers GTest::gtest)
target_compile_definitions(wsdf_runtime_test_util PRIVATE
  WSDF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data" WSDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wsdf_target_options(wsdf_runtime_test_util)

wsdf_add_gtest(NAME daemon_runtime_tests
  SOURCES
    bounded_queue_test.cc
    odometry_wait_buffer_test.cc
    pipeline_test.cc
    rate_limited_logger_test.cc
    sensor_to_scan_test.cc
    time_ordering_stage_test.cc
    worker_pool_test.cc
  LIBS wsdf_runtime_lib wsdf_runtime_test_util wsdf_synth)
target_compile_definitions(daemon_runtime_tests PRIVATE WSDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The real daemon process (notify protocol, SIGTERM, --check-config).
wsdf_add_gtest(NAME daemon_process_tests
  SOURCES daemon_process_test.cc
  LIBS wsdf_runtime_test_util)
target_compile_definitions(daemon_process_tests PRIVATE WSDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(daemon_process_tests wsdf-slamd)
