target_sources(wsdf_core PRIVATE
  slam_back_end.cc
  slam_state.cc
  slam_system.cc
)
