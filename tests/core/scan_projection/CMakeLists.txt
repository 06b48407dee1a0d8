wsdf_add_gtest(NAME scan_projection_tests
  SOURCES
    deskew_points_test.cc
    scan_projection_options_test.cc
    scan_projector_test.cc
    sensor_mount_test.cc
  LIBS wsdf_core)
