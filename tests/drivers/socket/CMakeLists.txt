wsdf_add_gtest(NAME drivers_socket_tests
  SOURCES
    kernel_receive_stamp_test.cc
  LIBS wsdf_drivers)
