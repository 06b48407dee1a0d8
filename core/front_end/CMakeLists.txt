target_sources(wsdf_core PRIVATE
  front_end.cc
  motion_filter.cc
  odometry_calibrator.cc
  scan_filter.cc
  wide_search.cc
)
