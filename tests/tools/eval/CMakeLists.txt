# Runs the wsdf-eval and wsdf-carmen2tum binaries end to end on the real CSAIL data.
find_package(nlohmann_json 3 REQUIRED)
wsdf_add_gtest(NAME eval_tools_tests
  SOURCES eval_tools_test.cc
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(eval_tools_tests PRIVATE
  WSDF_EVAL_BINARY="$<TARGET_FILE:wsdf-eval>"
  WSDF_CARMEN2TUM_BINARY="$<TARGET_FILE:wsdf-carmen2tum>")
add_dependencies(eval_tools_tests wsdf-eval wsdf-carmen2tum)
