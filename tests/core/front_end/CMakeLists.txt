wsdf_add_gtest(NAME core_front_end_tests
  SOURCES
    front_end_test.cc
    wide_search_test.cc
    motion_filter_test.cc
    odometry_calibrator_test.cc
    scan_filter_test.cc
  LIBS wsdf_core)
