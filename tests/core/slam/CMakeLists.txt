wsdf_add_gtest(NAME slam_tests
  SOURCES
    slam_back_end_test.cc
    slam_system_test.cc
  LIBS wsdf_core)
