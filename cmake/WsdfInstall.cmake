# Install layout (`cmake --install`, and the Debian package built by scripts/package.sh):
#   bin/                     every program (wsdf_install_program)
#   etc/wsdf-slam/           config/*.yaml, config/can/*.yaml          (/etc/wsdf-slam for a /usr install)
#   lib/systemd/system/      systemd/*.service                         (/lib/systemd/system for /usr)
#   share/wsdf-slam/         shipped data: share/ of the source tree (vocabulary, web page, ...)
#   share/doc/wsdf-slam/     README.md, copyright
include(GNUInstallDirs)

if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(wsdf_default_config_dir /etc/wsdf-slam)
  set(wsdf_default_unit_dir /lib/systemd/system)  # Debian 12: units outside /lib are flagged by lintian
else()
  set(wsdf_default_config_dir ${CMAKE_INSTALL_SYSCONFDIR}/wsdf-slam)
  set(wsdf_default_unit_dir lib/systemd/system)
endif()
set(WSDF_INSTALL_CONFIG_DIR ${wsdf_default_config_dir} CACHE STRING "Where the configs are installed")
set(WSDF_INSTALL_UNIT_DIR ${wsdf_default_unit_dir} CACHE STRING "Where the systemd units are installed")
set(WSDF_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/wsdf-slam CACHE STRING "Where shipped data is installed")

# wsdf_install_program(<target>): makes <target> a program users run. It links the build info that its
# `--version` prints (call `app.set_version_flag("--version", wsdf::VersionLine("<target>"))` in main(), see
# daemon/version/build_info.h), installs it to bin/, and registers it for the --version test and the package
# file-list test.
# `DESTINATION dir` overrides bin/ (the daemon goes to sbin/).
function(wsdf_install_program target)
  cmake_parse_arguments(ARG "" "DESTINATION" "" ${ARGN})
  if(NOT ARG_DESTINATION)
    set(ARG_DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  target_link_libraries(${target} PRIVATE wsdf_build_info)
  install(TARGETS ${target} RUNTIME DESTINATION ${ARG_DESTINATION})
  set_property(GLOBAL APPEND PROPERTY WSDF_PROGRAMS ${target})
endfunction()

# The files that are not programs. Globbed at configure time (CONFIGURE_DEPENDS re-globs on every build), so
# a new config or unit is installed without editing this file.
function(wsdf_install_data_files)
  file(GLOB configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/*.yaml)
  file(GLOB can_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/can/*.yaml)
  file(GLOB units CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/systemd/*.service ${PROJECT_SOURCE_DIR}/systemd/*.socket)
  install(FILES ${configs} DESTINATION ${WSDF_INSTALL_CONFIG_DIR})
  install(FILES ${can_configs} DESTINATION ${WSDF_INSTALL_CONFIG_DIR}/can)
  if(units)
    install(FILES ${units} DESTINATION ${WSDF_INSTALL_UNIT_DIR})
  endif()
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/share)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/ DESTINATION ${WSDF_INSTALL_DATA_DIR})
  endif()
  install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/wsdf-slam)
  # The conffiles of the Debian package: every installed config, as an absolute path on the target.
  set(config_dir ${WSDF_INSTALL_CONFIG_DIR})
  if(NOT IS_ABSOLUTE ${config_dir})
    set(config_dir ${CMAKE_INSTALL_PREFIX}/${config_dir})
  endif()
  set(conffiles "")
  foreach(file ${configs})
    get_filename_component(name ${file} NAME)
    list(APPEND conffiles ${config_dir}/${name})
  endforeach()
  foreach(file ${can_configs})
    get_filename_component(name ${file} NAME)
    list(APPEND conffiles ${config_dir}/can/${name})
  endforeach()
  set(unit_names "")
  foreach(file ${units})
    get_filename_component(name ${file} NAME)
    list(APPEND unit_names ${name})
  endforeach()
  set_property(GLOBAL PROPERTY WSDF_CONFFILES "${conffiles}")
  set_property(GLOBAL PROPERTY WSDF_UNIT_NAMES "${unit_names}")
endfunction()
