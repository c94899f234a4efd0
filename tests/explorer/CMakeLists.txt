# Screenshot regression tests of medialoop-explorer --headless (OSMesa, no display needed).
#
# Each test renders one fixed scene with the real binary and compares it with the reference
# PNG of the same name in screenshots/: a pixel differs when any channel differs by more
# than 8/255, and the test fails when more than 1% of the pixels differ. On failure the
# render and a diff image (differing pixels red over a faded copy of the reference) are
# left in ${CMAKE_CURRENT_BINARY_DIR}/out. Every render and every reference must also pass
# content checks (not blank, the layer's expected colours present).
#
# Regenerate the references (after an intended visual change), then look at them:
#   cmake --build build --target update-screenshots      (or: bash scripts/update-screenshots.sh)
if(NOT TARGET medialoop-explorer)
  return()
endif()
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(explorer_screenshot_tests ScreenshotTests.cpp)
target_link_libraries(explorer_screenshot_tests PRIVATE medialoop_core GTest::gtest_main ${STB_LIBRARY})
target_include_directories(explorer_screenshot_tests SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_compile_options(explorer_screenshot_tests PRIVATE ${MEDIALOOP_WARNINGS})
target_compile_definitions(explorer_screenshot_tests PRIVATE
  EXPLORER_BIN="$<TARGET_FILE:medialoop-explorer>"
  SCREENSHOT_DIR="${PROJECT_SOURCE_DIR}/screenshots"
  SCREENSHOT_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(explorer_screenshot_tests medialoop-explorer)
gtest_discover_tests(explorer_screenshot_tests
  TEST_PREFIX "explorer."
  PROPERTIES LABELS explorer TIMEOUT 600
  DISCOVERY_TIMEOUT 60)

# Unit tests of the explorer's non-GL pieces, on real pipeline runs (no context needed).
add_executable(explorer_unit_tests LfsDifferenceTests.cpp ComparisonSpecTests.cpp ModelCancelTests.cpp PickTests.cpp RunParametersTests.cpp
  OutputNamesTests.cpp FrameTimesTests.cpp StaleParametersTests.cpp BatchJobsTests.cpp CameraTests.cpp
  SideBySideTests.cpp EvTableTests.cpp InputQueueTests.cpp PanelLayoutTests.cpp WorkerPriorityTests.cpp)
target_link_libraries(explorer_unit_tests PRIVATE medialoop_explorer_lib GTest::gtest_main)
target_compile_options(explorer_unit_tests PRIVATE ${MEDIALOOP_WARNINGS})
target_compile_definitions(explorer_unit_tests PRIVATE SCREENSHOT_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
  MEDIALOOP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(explorer_unit_tests
  TEST_PREFIX "explorer."
  PROPERTIES LABELS explorer TIMEOUT 300
  DISCOVERY_TIMEOUT 60)

add_custom_target(update-screenshots
  COMMAND ${CMAKE_COMMAND} -E env MEDIALOOP_UPDATE_SCREENSHOTS=1 $<TARGET_FILE:explorer_screenshot_tests>
  DEPENDS explorer_screenshot_tests medialoop-explorer
  COMMENT "Re-rendering the explorer reference screenshots into ${PROJECT_SOURCE_DIR}/screenshots"
  USES_TERMINAL)
