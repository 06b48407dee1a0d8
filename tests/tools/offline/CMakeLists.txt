wsdf_add_gtest(NAME offline_tests
  SOURCES offline_regression_test.cc
  LIBS wsdf_offline_runner wsdf_daemon_lib)
