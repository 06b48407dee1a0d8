wsdf_add_gtest(NAME carmen_drift_tests
  SOURCES odometry_drift_test.cc drift_carmen_log_test.cc
  LIBS wsdf_carmen_drift)
