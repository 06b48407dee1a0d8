wsdf_add_gtest(NAME daemon_files_tests
  SOURCES
    evaluation_report_test.cc
    output_set_test.cc
    overwritten_input_test.cc
    relations_file_test.cc
    text_file_error_test.cc
    text_file_lines_test.cc
    tum_trajectory_file_test.cc
  LIBS wsdf_daemon_lib)
