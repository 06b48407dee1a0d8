# Relocalisation (bag of words over submap images): pure computation, but it links OpenCV (features2d for
# FAST and ORB) and zlib (the vocabulary file's CRC-32), so it is its own library and wsdf_core stays
# Eigen-only.
find_package(OpenCV REQUIRED COMPONENTS core features2d imgproc)
find_package(ZLIB REQUIRED)
add_library(wsdf_relocalisation STATIC
  # The Localiser's relocalisation by appearance lives with the localiser's sources but needs this library.
  ../localisation/bow_relocalisation_candidate_source.cc
  ../localisation/saved_submap_appearance.cc
  bow_database.cc
  bow_loop_closure_proposer.cc
  bow_vector.cc
  geometric_verifier.cc
  keypoint_quadtree.cc
  query_map_builder.cc
  relocalisation_consistency_check.cc
  relocaliser.cc
  submap_feature_extractor.cc
  vocabulary.cc
  wall_direction_histogram.cc
)
target_link_libraries(wsdf_relocalisation PUBLIC wsdf_core ${OpenCV_LIBS} ZLIB::ZLIB)
target_include_directories(wsdf_relocalisation SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
wsdf_target_options(wsdf_relocalisation)
