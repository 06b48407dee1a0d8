wsdf_add_gtest(NAME core_back_end_tests
  SOURCES
    pose_graph_2d_test.cc
  LIBS wsdf_core)
