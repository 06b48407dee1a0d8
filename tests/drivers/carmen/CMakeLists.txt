wsdf_add_gtest(NAME carmen_driver_tests
  SOURCES
    carmen_log_error_test.cc
    carmen_log_parser_test.cc
    carmen_log_reader_test.cc
    carmen_real_logs_test.cc
    carmen_trajectory_test.cc
    gzip_line_reader_test.cc
    odom_increment_accumulator_test.cc
    text_tokens_test.cc
  LIBS wsdf_drivers)
