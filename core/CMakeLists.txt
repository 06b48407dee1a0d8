# wsdf_core: pure computation. No sockets, threads, files or YAML; depends on Eigen only.
add_library(wsdf_core STATIC)
# Sources by stage: common/ (poses, scans, clocks), map/ (WSDF, occupancy, tiled grids),
# matching/ (LM, GN, branch and bound), front_end/, submaps/, back_end/, slam/, localisation/,
# relocalisation/, odometry/, scan_projection/, evaluation/ — each adds its files below.
# Sources by stage: common/ (poses, scans, clocks), map/ (WSDF, occupancy, tiled grids),
# matching/ (LM, GN, branch and bound), front_end/, submaps/, back_end/, slam/, localisation/,
# relocalisation/, odometry/, scan_projection/, evaluation/ — each adds its files below.
target_include_directories(wsdf_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wsdf_core PUBLIC Eigen3::Eigen)
wsdf_target_options(wsdf_core)
wsdf_add_subdirectories()
