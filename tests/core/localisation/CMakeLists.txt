wsdf_add_gtest(NAME localisation_tests
  SOURCES
    localiser_test.cc
    nearby_submaps_candidate_source_test.cc
  LIBS wsdf_core)
