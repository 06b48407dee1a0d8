wsdf_add_gtest(NAME reloc_bench_tests
  SOURCES relocalisation_csail_test.cc
  LIBS wsdf_reloc_bench wsdf_daemon_lib)
target_compile_definitions(reloc_bench_tests PRIVATE WSDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
