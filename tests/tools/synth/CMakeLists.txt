wsdf_add_gtest(NAME synth_tests
  SOURCES
    can_recording_synthesiser_test.cc
    carmen_motion_profile_test.cc
    recording_synthesis_test.cc
    ring_return_model_test.cc
    rs16_recording_synthesiser_test.cc
    synth_round_trip_test.cc
  LIBS wsdf_synth)
target_compile_definitions(synth_tests PRIVATE WSDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The program itself: a good run writes both files, a bad input fails with a message and writes nothing.
add_test(NAME SynthCli.GoodRunAndBadInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/synth_cli_test.sh $<TARGET_FILE:wsdf-synth-recording>
                 ${PROJECT_SOURCE_DIR})

# The whole MIT CSAIL log synthesises (the gyro clips at the odometry jump); the recording it writes into
# the build directory is the fixture of the hardware-in-loop tests (tests/tools/hil).
set(WSDF_HIL_RECORDING_DIR ${PROJECT_BINARY_DIR}/hil-data)  # Also named in tests/tools/hil.
add_test(NAME SynthCli.WholeCsailLog
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/synth_whole_log_test.sh $<TARGET_FILE:wsdf-synth-recording>
                 ${PROJECT_SOURCE_DIR} ${WSDF_HIL_RECORDING_DIR})
set_tests_properties(SynthCli.WholeCsailLog PROPERTIES FIXTURES_SETUP wsdf_csail_recording TIMEOUT 180)
