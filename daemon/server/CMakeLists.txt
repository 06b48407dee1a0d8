# The pose server: what clients see of the daemon (pose socket, protocol).
target_sources(wsdf_daemon_lib PRIVATE
  pose_message.cc
)
