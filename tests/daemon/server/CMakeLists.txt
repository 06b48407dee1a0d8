wsdf_add_gtest(NAME daemon_server_tests
  SOURCES
    pose_server_options_loader_test.cc
  LIBS wsdf_daemon_lib)
