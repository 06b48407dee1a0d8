# 3D LiDAR frame -> 2D scan in the base frame (ring selection or height band) with per-point de-skew.
target_sources(wsdf_core PRIVATE
  deskew_points.cc
  scan_projection_options.cc
  scan_projector.cc
  sensor_mount.cc
)
