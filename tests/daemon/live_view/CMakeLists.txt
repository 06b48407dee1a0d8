wsdf_add_gtest(NAME daemon_live_view_tests
  SOURCES
    foxglove_messages_test.cc
    foxglove_wire_test.cc
    live_map_test.cc
    live_view_options_loader_test.cc
    live_view_outbox_test.cc
    live_view_server_test.cc
  LIBS wsdf_pose_server_testing)
