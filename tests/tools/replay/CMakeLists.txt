wsdf_add_gtest(NAME replay_tests
  SOURCES
    replay_session_test.cc
    replay_time_map_test.cc
  LIBS wsdf_replay)
