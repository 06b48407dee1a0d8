target_sources(wsdf_core PRIVATE
  ackermann_kinematics.cc
  differential_drive_kinematics.cc
  odometry_integrator.cc
  timed_pose_buffer.cc
  wheel_odometry_model.cc
  wheel_tick_counter.cc
)
