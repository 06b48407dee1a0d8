wsdf_add_gtest(NAME core_tests
  SOURCES
    clock_mapper_test.cc
    deming_line_fit_test.cc
    front_end_test.cc
    gauss_newton_scan_matcher_test.cc
    levenberg_marquardt_scan_matcher_test.cc
    map_image_test.cc
    motion_filter_test.cc
    occupancy_grid_test.cc
    pose2d_test.cc
    scan_filter_test.cc
    scan_normal_equations_test.cc
    tiled_grid_test.cc
    wsdf_cell_test.cc
    wsdf_map_test.cc
  LIBS wsdf_core)
wsdf_add_subdirectories()
