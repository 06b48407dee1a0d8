# The Debian package (packaging/, cmake/WsdfPackage.cmake): built with CPack from this build (or given in
# $WSDF_DEB), extracted with dpkg -x into a scratch root, its programs run, its file list and control files
# checked. Label `package`: `ctest -L package`; the sanitizer run skips it (-LE package).
if(WSDF_BUILD_PACKAGE)
  get_property(wsdf_programs GLOBAL PROPERTY WSDF_PROGRAMS)
  get_property(wsdf_conffiles GLOBAL PROPERTY WSDF_CONFFILES)
  get_property(wsdf_unit_names GLOBAL PROPERTY WSDF_UNIT_NAMES)
  list(JOIN wsdf_programs " " programs)
  list(JOIN wsdf_conffiles " " conffiles)
  list(JOIN wsdf_unit_names " " units)
  set(unit_dir ${WSDF_INSTALL_UNIT_DIR})
  if(NOT IS_ABSOLUTE ${unit_dir})
    set(unit_dir ${CMAKE_INSTALL_PREFIX}/${unit_dir})
  endif()
  add_test(NAME package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(package PROPERTIES
    LABELS package
    TIMEOUT 600
    RUN_SERIAL TRUE
    ENVIRONMENT "WSDF_VERSION=${PROJECT_VERSION};WSDF_BIN_DIR=${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR};WSDF_SBIN_DIR=${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_SBINDIR};WSDF_PROGRAMS=${programs};WSDF_CONFFILES=${conffiles};WSDF_UNIT_DIR=${unit_dir};WSDF_UNITS=${units}")
endif()
