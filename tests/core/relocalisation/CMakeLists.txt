wsdf_add_gtest(NAME core_relocalisation_tests
  SOURCES
    bow_database_test.cc
    bow_loop_closure_proposer_test.cc
    geometric_verifier_test.cc
    keypoint_quadtree_test.cc
    relocaliser_test.cc
    vocabulary_test.cc
    wall_direction_histogram_test.cc
  LIBS wsdf_relocalisation)
