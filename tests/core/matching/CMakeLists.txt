wsdf_add_gtest(NAME core_matching_tests
  SOURCES
    adaptive_voxel_filter_test.cc
    gauss_newton_scan_matcher_test.cc
    levenberg_marquardt_scan_matcher_test.cc
    scan_normal_equations_test.cc
    branch_and_bound_scan_matcher_test.cc
    precomputation_grid_stack_test.cc
    probability_grid_test.cc
  LIBS wsdf_core)

# Integration: real scans of intel-corrected read through the CARMEN driver.
wsdf_add_gtest(NAME core_matching_real_data_tests
  SOURCES branch_and_bound_real_data_test.cc
  LIBS wsdf_core wsdf_drivers)
