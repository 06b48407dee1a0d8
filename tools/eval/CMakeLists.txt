find_package(CLI11 REQUIRED)
add_executable(wsdf-eval eval_main.cc)
target_link_libraries(wsdf-eval PRIVATE wsdf_daemon_lib wsdf_core CLI11::CLI11)
wsdf_target_options(wsdf-eval)
