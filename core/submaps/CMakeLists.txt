target_sources(wsdf_core PRIVATE
  active_submaps.cc
  submap.cc
)
