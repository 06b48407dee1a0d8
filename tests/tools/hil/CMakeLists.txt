# Hardware-in-loop tests: the real wsdf-slamd on loopback fed by wsdf-replay, a client on its pose socket
# (tests/tools/hil/hil.py). The whole-CSAIL recording is made once by SynthCli.WholeCsailLog (fixture).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(WSDF_HIL_RECORDING_DIR ${PROJECT_BINARY_DIR}/hil-data)  # Written by SynthCli.WholeCsailLog.
set(WSDF_HIL_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/hil.py)

function(wsdf_add_hil_test NAME SCENARIO TIMEOUT)
  add_test(NAME Hil.${NAME}
           COMMAND ${Python3_EXECUTABLE} -u ${WSDF_HIL_SCRIPT} ${SCENARIO} --build ${PROJECT_BINARY_DIR}
                   --source ${PROJECT_SOURCE_DIR} --recording ${WSDF_HIL_RECORDING_DIR} ${ARGN})
  set_tests_properties(Hil.${NAME} PROPERTIES TIMEOUT ${TIMEOUT} SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
                       LABELS hil)
endfunction()

wsdf_add_hil_test(CsailRecording4x csail 420 --speed 4)
set_tests_properties(Hil.CsailRecording4x PROPERTIES FIXTURES_REQUIRED wsdf_csail_recording)
wsdf_add_hil_test(Excerpt1xVsOfflineGapsGarbageCpu excerpt_1x 240)
# Issue 8: the daemon's trajectory within 10 % of wsdf-offline's on the same 11 s excerpt (replayed at 2x).
wsdf_add_hil_test(DaemonMatchesOfflineOnAnExcerpt parity 300 --speed 2)
wsdf_add_hil_test(CanSilentTenSeconds can_silent 120)
wsdf_add_hil_test(Kill9DuringSave kill9_during_save 180)
wsdf_add_hil_test(Helios16pCapture helios 60)
wsdf_add_hil_test(ReplayToVcan vcan 30)
# Issue 8 life cycle: SIGTERM saves the state; a restart with --load-state localises in it (map unchanged).
wsdf_add_hil_test(SigtermSavesStateRestartLocalises state_restart 300 --speed 2)
