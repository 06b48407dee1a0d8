target_sources(wsdf_core PRIVATE
  active_submaps.cc
  composite_map_image.cc
  submap.cc
)
