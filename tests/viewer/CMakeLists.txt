# The replay viewer in a real browser (headless Chromium); the screenshot is kept in
# build/test_artefacts/.
add_test(NAME viewer.ReplayRendersInHeadlessChromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:animat>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_artefacts)
set_tests_properties(viewer.ReplayRendersInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 600)
