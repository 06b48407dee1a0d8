wsdf_add_gtest(NAME drivers_can_tests
  SOURCES
    can_bus_status_test.cc
    can_filter_test.cc
    can_frame_bytes_test.cc
    can_message_decoder_test.cc
    can_message_encoder_test.cc
    can_message_map_test.cc
    can_receive_metadata_test.cc
    can_signal_codec_test.cc
    can_signal_test.cc
    candump_line_test.cc
    candump_log_reader_test.cc
    candump_log_writer_test.cc
    socketcan_reader_test.cc
    socketcan_vcan_test.cc
  LIBS wsdf_drivers)
