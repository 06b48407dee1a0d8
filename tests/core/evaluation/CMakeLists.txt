wsdf_add_gtest(NAME evaluation_tests
  SOURCES
    ate_metric_test.cc
    relations_metric_test.cc
    summary_statistics_test.cc
    trajectory_index_test.cc
  LIBS wsdf_core)

# Integration: the metric on the real CSAIL log, read through the driver and the relations reader.
wsdf_add_gtest(NAME evaluation_real_data_tests
  SOURCES evaluation_real_data_test.cc
  LIBS wsdf_core wsdf_drivers wsdf_daemon_lib)
