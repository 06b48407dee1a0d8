# The fake service and a blocking line client, shared by the server tests and pose_server_fixture.
add_library(wsdf_pose_server_testing STATIC
  fake_daemon_service.cc
  line_client.cc
  pose_server_harness.cc
)
target_link_libraries(wsdf_pose_server_testing PUBLIC wsdf_daemon_lib Threads::Threads)
target_include_directories(wsdf_pose_server_testing PUBLIC ${PROJECT_SOURCE_DIR})
wsdf_target_options(wsdf_pose_server_testing)

wsdf_add_gtest(NAME daemon_server_tests
  SOURCES
    log_rate_limiter_test.cc
    pose_server_options_loader_test.cc
    pose_server_test.cc
  LIBS wsdf_pose_server_testing)
target_compile_definitions(daemon_server_tests PRIVATE WSDF_PROJECT_VERSION="${PROJECT_VERSION}")
