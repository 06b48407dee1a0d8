target_sources(wsdf_drivers PRIVATE
  can_bus_status.cc
  can_filter.cc
  can_frame_bytes.cc
  can_measurement_fields.cc
  can_message_decoder.cc
  can_message_encoder.cc
  can_message_map.cc
  can_receive_metadata.cc
  can_signal.cc
  can_signal_codec.cc
  candump_line.cc
  candump_log_reader.cc
  candump_log_writer.cc
  socketcan_reader.cc
)
