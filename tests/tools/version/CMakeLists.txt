# Every program (wsdf_install_program) answers --version with its name, the version and the git commit, and
# exits 0.
get_property(wsdf_programs GLOBAL PROPERTY WSDF_PROGRAMS)
foreach(program ${wsdf_programs})
  add_test(NAME Version.${program}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/version_test.sh $<TARGET_FILE:${program}> ${program}
                   ${PROJECT_VERSION})
endforeach()
