# libFuzzer targets for the CAN inputs. Seeds are in corpus/<fuzzer>/; run a bounded session on a copy, e.g.
#   cp -r fuzz/can/corpus/candump_line_fuzzer /tmp/c && <build>/fuzz/can/candump_line_fuzzer -max_total_time=60 /tmp/c
wsdf_add_fuzzer(NAME candump_line_fuzzer SOURCES candump_line_fuzzer.cc LIBS wsdf_drivers)
wsdf_add_fuzzer(NAME can_frame_fuzzer SOURCES can_frame_fuzzer.cc LIBS wsdf_drivers)
wsdf_add_fuzzer(NAME can_config_fuzzer SOURCES can_config_fuzzer.cc LIBS wsdf_daemon_lib)
