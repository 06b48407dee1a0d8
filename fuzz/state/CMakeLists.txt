# Saved state files (wsdf-offline --load-state, the daemon's map at start): the framing and the payload.
wsdf_add_fuzzer(NAME slam_state_fuzzer SOURCES slam_state_fuzzer.cc LIBS wsdf_daemon_lib)
