wsdf_add_gtest(NAME offline_tests
  SOURCES offline_regression_test.cc offline_slam_regression_test.cc
  LIBS wsdf_offline_runner wsdf_daemon_lib wsdf_carmen_drift)
add_test(NAME OfflineCli.GoodRunAndBadInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/offline_cli_test.sh $<TARGET_FILE:wsdf-offline>
                 ${PROJECT_SOURCE_DIR}/tests/data)

wsdf_add_gtest(NAME offline_pcap_input_tests
  SOURCES pcap_input_test.cc
  LIBS wsdf_offline_runner wsdf_synth)
target_compile_definitions(offline_pcap_input_tests PRIVATE WSDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME OfflineCli.SaveLoadLocaliseAndBadStateFiles
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/offline_state_cli_test.sh $<TARGET_FILE:wsdf-offline>
                 ${PROJECT_SOURCE_DIR}/tests/data)
add_test(NAME OfflineCli.DriftingIntelVBelowHalfAMetre
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drifting_intel_cli_test.sh ${PROJECT_SOURCE_DIR}/bench
                 ${PROJECT_SOURCE_DIR}/tests/data $<TARGET_FILE:wsdf-carmen-drift> $<TARGET_FILE:wsdf-carmen2tum>
                 $<TARGET_FILE:wsdf-offline> $<TARGET_FILE:wsdf-eval>)
