wsdf_add_gtest(NAME core_odometry_tests
  SOURCES
    ackermann_kinematics_test.cc
    differential_drive_kinematics_test.cc
    odometry_integrator_test.cc
    timed_pose_buffer_test.cc
    wheel_odometry_model_test.cc
    wheel_tick_counter_test.cc
  LIBS wsdf_core)
