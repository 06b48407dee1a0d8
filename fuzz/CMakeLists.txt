# libFuzzer targets for every decoder and parser of external input. Configure with clang++ and
# -DWSDF_BUILD_FUZZERS=ON (scripts/fuzz.sh does it); the whole tree is then built with fuzzer coverage.
function(wsdf_add_fuzzer)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS})
  target_link_options(${ARG_NAME} PRIVATE -fsanitize=fuzzer)
  wsdf_target_options(${ARG_NAME})
endfunction()

wsdf_add_subdirectories()
