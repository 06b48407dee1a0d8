# wsdf_build_info: the version and git commit every program prints for --version (see cmake/WsdfInstall.cmake,
# wsdf_install_program). The source is generated at configure time; CMake re-runs when HEAD moves.
configure_file(build_info.cc.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc @ONLY)
add_library(wsdf_build_info STATIC ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc)
target_include_directories(wsdf_build_info PUBLIC ${PROJECT_SOURCE_DIR})
wsdf_target_options(wsdf_build_info)
