wsdf_add_gtest(NAME core_common_tests
  SOURCES
    clock_mapper_test.cc
    pose2d_test.cc
    se2_alignment_test.cc
  LIBS wsdf_core)
