# Trajectory, relations and evaluation-report files (used by the daemon and by wsdf-eval / wsdf-carmen2tum).
find_package(nlohmann_json 3 REQUIRED)
target_sources(wsdf_daemon_lib PRIVATE
  evaluation_report.cc
  map_name.cc
  output_set.cc
  overwritten_input.cc
  relations_file.cc
  text_file_error.cc
  text_file_lines.cc
  tum_trajectory_file.cc
)
target_link_libraries(wsdf_daemon_lib PUBLIC nlohmann_json::nlohmann_json)

# Reading a relocalisation vocabulary file: apart, so that only what relocalises links OpenCV.
add_library(wsdf_vocabulary_file STATIC vocabulary_file.cc)
target_link_libraries(wsdf_vocabulary_file PUBLIC wsdf_daemon_lib wsdf_relocalisation)
wsdf_target_options(wsdf_vocabulary_file)
