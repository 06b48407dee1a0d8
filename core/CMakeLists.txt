# wsdf_core: pure computation. No sockets, threads, files or YAML; depends on Eigen only.
add_library(wsdf_core STATIC)
target_sources(wsdf_core PRIVATE
  clock_mapper.cc
  deming_line_fit.cc
  front_end.cc
  gauss_newton_scan_matcher.cc
  map_image.cc
  hector_gn_matcher.cc
  levenberg_marquardt_scan_matcher.cc
  motion_filter.cc
  occupancy_grid.cc
  scan_filter.cc
  scan_match_result.cc
  scan_normal_equations.cc
  wsdf_lm_matcher.cc
  wsdf_map.cc
)
target_include_directories(wsdf_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wsdf_core PUBLIC Eigen3::Eigen)
wsdf_target_options(wsdf_core)
wsdf_add_subdirectories()
