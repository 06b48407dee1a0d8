target_sources(wsdf_daemon_lib PRIVATE
  can_config.cc
  can_config_loader.cc
  daemon_config_loader.cc
)
