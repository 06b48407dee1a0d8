# What live-view clients send: binary service calls and the Sec-WebSocket-Protocol header (daemon/live_view).
wsdf_add_fuzzer(NAME foxglove_wire_fuzzer SOURCES foxglove_wire_fuzzer.cc LIBS wsdf_daemon_lib)
