find_package(CLI11 REQUIRED)
add_executable(pose_server_fixture pose_server_fixture.cc)
target_link_libraries(pose_server_fixture PRIVATE wsdf_pose_server_testing CLI11::CLI11)
wsdf_target_options(pose_server_fixture)

wsdf_add_gtest(NAME wsdf_ctl_tests
  SOURCES
    child_process.cc
    wsdf_ctl_test.cc
  LIBS wsdf_daemon_lib)
add_dependencies(wsdf_ctl_tests wsdf-ctl pose_server_fixture)
target_compile_definitions(wsdf_ctl_tests PRIVATE
  WSDF_CTL_PATH="$<TARGET_FILE:wsdf-ctl>"
  WSDF_FIXTURE_PATH="$<TARGET_FILE:pose_server_fixture>"
  WSDF_PYTHON_CLIENT="${CMAKE_CURRENT_SOURCE_DIR}/pose_client_test.py")
