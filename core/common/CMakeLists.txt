target_sources(wsdf_core PRIVATE
  clock_mapper.cc
  se2_alignment.cc
)
