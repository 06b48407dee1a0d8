# The Debian package (scripts/package.sh): CPack's DEB generator over the install rules of WsdfInstall.cmake.
# Run-time dependencies come from dpkg-shlibdeps; the installed configs are conffiles; the maintainer scripts
# (packaging/debian/) create the service's system user and keep systemd informed.
set(WSDF_PACKAGE_MAINTAINER "wsdf-slam maintainers <wsdf-slam@users.noreply.github.com>"
    CACHE STRING "Maintainer field of the Debian package")

get_property(wsdf_conffiles GLOBAL PROPERTY WSDF_CONFFILES)
get_property(wsdf_unit_names GLOBAL PROPERTY WSDF_UNIT_NAMES)
list(JOIN wsdf_conffiles "\n" WSDF_CONFFILES_TEXT)
list(JOIN wsdf_unit_names " " WSDF_UNIT_NAMES_TEXT)
set(wsdf_control_dir ${PROJECT_BINARY_DIR}/packaging/debian)
file(WRITE ${wsdf_control_dir}/conffiles.new "${WSDF_CONFFILES_TEXT}\n")
configure_file(${wsdf_control_dir}/conffiles.new ${wsdf_control_dir}/conffiles COPYONLY)
foreach(script postinst prerm postrm)
  configure_file(${PROJECT_SOURCE_DIR}/packaging/debian/${script}.in ${wsdf_control_dir}/${script} @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
                                  WORLD_EXECUTE)
endforeach()

# /usr/share/doc/wsdf-slam/changelog.gz, which dpkg and lintian expect of every package: one entry for this
# build (a native package: the version has no Debian revision).
string(TIMESTAMP wsdf_changelog_date "%a, %d %b %Y %H:%M:%S +0000" UTC)
file(WRITE ${wsdf_control_dir}/changelog
     "wsdf-slam (${PROJECT_VERSION}) unstable; urgency=medium\n\n"
     "  * Built by CPack (scripts/package.sh) from git ${WSDF_GIT_COMMIT}.\n\n"
     " -- ${WSDF_PACKAGE_MAINTAINER}  ${wsdf_changelog_date}\n")
file(ARCHIVE_CREATE OUTPUT ${wsdf_control_dir}/changelog.gz PATHS ${wsdf_control_dir}/changelog FORMAT raw
     COMPRESSION GZip COMPRESSION_LEVEL 9)
install(FILES ${wsdf_control_dir}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/wsdf-slam)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME wsdf-slam)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${WSDF_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "2D LiDAR SLAM daemon for robots (WSDF map, Levenberg-Marquardt)")
string(CONCAT CPACK_DEBIAN_PACKAGE_DESCRIPTION  # lines under 80 columns (lintian)
       "wsdf-slam estimates a robot's pose from a 2D LiDAR (or a RoboSense RS-16 /\n"
       "Helios-16P sliced to 2D) and wheel/IMU odometry over SocketCAN, on a map of\n"
       "weighted signed distances. The package ships the tools (wsdf-offline,\n"
       "wsdf-eval, wsdf-synth-recording, ...), the configuration in /etc/wsdf-slam\n"
       "and, once the daemon exists, its systemd service.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # wsdf-slam_VERSION_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")  # postinst creates the system user with it
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${wsdf_control_dir}/conffiles ${wsdf_control_dir}/postinst ${wsdf_control_dir}/prerm
    ${wsdf_control_dir}/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_STRIP_FILES TRUE)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)
