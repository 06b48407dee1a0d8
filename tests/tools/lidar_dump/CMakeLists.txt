add_test(NAME LidarDumpCli.RealCaptureAndBadInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lidar_dump_cli_test.sh $<TARGET_FILE:wsdf-lidar-dump>
                 ${PROJECT_SOURCE_DIR}/tests/data)
