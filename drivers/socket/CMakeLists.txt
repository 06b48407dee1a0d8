#Socket helpers shared by the UDP(RoboSense) and SocketCAN inputs.
target_sources(wsdf_drivers PRIVATE kernel_receive_stamp.cc)
