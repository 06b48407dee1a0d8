wsdf_add_gtest(NAME daemon_state_tests
  SOURCES
    slam_state_codec_test.cc
    slam_state_file_test.cc
  LIBS wsdf_daemon_lib)
