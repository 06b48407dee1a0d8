# wsdf-slamd: the daemon. main only parses the command line and wires the runtime together.
find_package(CLI11 REQUIRED)
add_executable(wsdf-slamd wsdf_slamd_main.cc)
target_link_libraries(wsdf-slamd PRIVATE wsdf_runtime_lib CLI11::CLI11)
target_compile_definitions(wsdf-slamd PRIVATE WSDF_VERSION="${PROJECT_VERSION}")
wsdf_target_options(wsdf-slamd)
install(TARGETS wsdf-slamd RUNTIME DESTINATION sbin)
