target_sources(wsdf_core PRIVATE
  deming_line_fit.cc
  map_image.cc
  occupancy_grid.cc
  wsdf_map.cc
)
