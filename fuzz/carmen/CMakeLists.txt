# CARMEN log lines (FLASER / ROBOTLASER1 / ODOM) and the TUM / relations line parsers.
wsdf_add_fuzzer(NAME carmen_line_fuzzer SOURCES carmen_line_fuzzer.cc LIBS wsdf_drivers)
wsdf_add_fuzzer(NAME trajectory_text_fuzzer SOURCES trajectory_text_fuzzer.cc LIBS wsdf_daemon_lib)
wsdf_add_fuzzer(NAME carmen_log_fuzzer SOURCES carmen_log_fuzzer.cc LIBS wsdf_drivers)
