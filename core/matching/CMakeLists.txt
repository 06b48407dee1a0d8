target_sources(wsdf_core PRIVATE
  adaptive_voxel_filter.cc
  branch_and_bound_scan_matcher.cc
  gauss_newton_scan_matcher.cc
  hector_gn_matcher.cc
  levenberg_marquardt_scan_matcher.cc
  precomputation_grid_stack.cc
  probability_grid.cc
  scan_match_result.cc
  scan_normal_equations.cc
  scan_to_map_matcher.cc
  wsdf_lm_matcher.cc
)
