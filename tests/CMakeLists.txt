find_package(GTest REQUIRED)
include(GoogleTest)

# wsdf_add_gtest(NAME <exe> SOURCES <files...> LIBS <targets...>): one test executable, its tests
# registered with CTest one by one. Tests find their fixtures through WSDF_TEST_DATA_DIR.
function(wsdf_add_gtest)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${ARG_NAME} PRIVATE
    WSDF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    WSDF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  wsdf_target_options(${ARG_NAME})
  gtest_discover_tests(${ARG_NAME} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

wsdf_add_subdirectories()
