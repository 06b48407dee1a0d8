# Configuration files users write: the front-end YAML (config/wsdf.yaml's front_end section).
wsdf_add_fuzzer(NAME front_end_config_fuzzer SOURCES front_end_config_fuzzer.cc LIBS wsdf_daemon_lib)
