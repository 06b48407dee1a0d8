wsdf_add_gtest(NAME submaps_tests
  SOURCES
    active_submaps_test.cc
    composite_map_image_test.cc
  LIBS wsdf_core)
