wsdf_add_gtest(NAME core_map_tests
  SOURCES
    deming_line_fit_test.cc
    map_image_test.cc
    occupancy_grid_test.cc
    tiled_grid_test.cc
    wsdf_cell_test.cc
    wsdf_map_test.cc
  LIBS wsdf_core)
