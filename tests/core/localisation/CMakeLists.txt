wsdf_add_gtest(NAME localisation_tests
  SOURCES
    bow_relocalisation_candidate_source_test.cc
    saved_submap_appearance_test.cc
    localiser_test.cc
    nearby_submaps_candidate_source_test.cc
  LIBS wsdf_core wsdf_relocalisation)
