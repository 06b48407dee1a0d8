target_sources(wsdf_core PRIVATE
  ate_metric.cc
  relations_metric.cc
  summary_statistics.cc
  trajectory_index.cc
)
