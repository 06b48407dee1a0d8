wsdf_add_gtest(NAME carmen_drift_tests
  SOURCES odometry_drift_test.cc
  LIBS wsdf_carmen_drift)
