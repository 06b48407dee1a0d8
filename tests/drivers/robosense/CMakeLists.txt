wsdf_add_gtest(NAME robosense_tests
  SOURCES
    lidar_pcd_writer_test.cc
    pcap_packet_source_test.cc
    pcap_writer_test.cc
    robosense_angle_file_test.cc
    robosense_calibration_test.cc
    robosense_difop_decoder_test.cc
    robosense_driver_test.cc
    robosense_frame_assembler_test.cc
    robosense_helios_reference_test.cc
    robosense_msop_decoder_test.cc
    robosense_packet_encoder_test.cc
    udp_frame_parser_test.cc
    udp_packet_source_test.cc
  LIBS wsdf_drivers)
