target_sources(wsdf_drivers PRIVATE
  carmen_log_error.cc
  carmen_log_parser.cc
  carmen_log_reader.cc
  carmen_trajectory.cc
  gzip_line_reader.cc
  odom_increment_accumulator.cc
  text_tokens.cc
)
