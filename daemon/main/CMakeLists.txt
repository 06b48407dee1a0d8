# wsdf-slamd: the daemon. main only parses the command line and wires the runtime together.
find_package(CLI11 REQUIRED)
add_executable(wsdf-slamd wsdf_slamd_main.cc)
target_link_libraries(wsdf-slamd PRIVATE wsdf_runtime_lib CLI11::CLI11)
wsdf_target_options(wsdf-slamd)
wsdf_install_program(wsdf-slamd DESTINATION ${CMAKE_INSTALL_SBINDIR})
