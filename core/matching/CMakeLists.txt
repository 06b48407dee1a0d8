target_sources(wsdf_core PRIVATE
  adaptive_voxel_filter.cc
  branch_and_bound_scan_matcher.cc
  precomputation_grid_stack.cc
  probability_grid.cc
)
