# RoboSense RS-16 / Helios-16P: pure decoders, frame assembly, packet encoder, and thin pcap/UDP I/O.
target_sources(wsdf_drivers PRIVATE
  lidar_pcd_writer.cc
  pcap_packet_source.cc
  pcap_writer.cc
  robosense_angle_file.cc
  robosense_calibration.cc
  robosense_difop_decoder.cc
  robosense_driver.cc
  robosense_frame_assembler.cc
  robosense_model.cc
  robosense_msop_decoder.cc
  robosense_packet_encoder.cc
  udp_frame_parser.cc
  udp_packet_source.cc
)
