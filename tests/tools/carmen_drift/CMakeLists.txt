wsdf_add_gtest(NAME carmen_drift_tests
  SOURCES odometry_drift_test.cc drift_carmen_log_test.cc
  LIBS wsdf_carmen_drift)
add_test(NAME CarmenDriftCli.WritesADriftedLogAndNeverItsInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/carmen_drift_cli_test.sh $<TARGET_FILE:wsdf-carmen-drift>
                 ${PROJECT_SOURCE_DIR}/tests/data)
