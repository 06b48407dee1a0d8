wsdf_add_gtest(NAME daemon_config_can_tests
  SOURCES
    can_config_loader_test.cc
    daemon_config_loader_test.cc
  LIBS wsdf_daemon_lib)
target_compile_definitions(daemon_config_can_tests PRIVATE WSDF_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
