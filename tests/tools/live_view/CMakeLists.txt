# The live view with real clients (tests/tools/live_view/live_view.py): Foxglove's client library under Node,
# and the page in headless Chromium. They replay a recording in real time: labelled hil (left out of the
# sanitizer run) and live_view. `npm ci` here is a fixture of the Foxglove test.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/live_view.py)

add_test(NAME LiveView.NpmCi COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.sh)
set_tests_properties(LiveView.NpmCi PROPERTIES FIXTURES_SETUP wsdf_live_view_npm SKIP_RETURN_CODE 77
                     TIMEOUT 300 RUN_SERIAL TRUE LABELS "live_view;hil")

foreach(scenario foxglove page)
  add_test(NAME LiveView.${scenario}
           COMMAND ${Python3_EXECUTABLE} -u ${script} ${scenario} --build ${PROJECT_BINARY_DIR}
                   --source ${PROJECT_SOURCE_DIR} --artefacts ${PROJECT_BINARY_DIR}/test-artefacts)
  set_tests_properties(LiveView.${scenario} PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
                       LABELS "live_view;hil")
endforeach()
set_tests_properties(LiveView.foxglove PROPERTIES FIXTURES_REQUIRED wsdf_live_view_npm)
