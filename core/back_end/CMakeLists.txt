# Ceres is computation (no I/O), so it may live in core; only the back-end's sources use it.
find_package(Ceres REQUIRED)
target_sources(wsdf_core PRIVATE
  pose_graph_2d.cc
)
target_link_libraries(wsdf_core PRIVATE Ceres::ceres)
