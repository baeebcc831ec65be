# Viewer tests: the real GLFW window under Xvfb. Only where the viewer is built.
if(NOT TARGET drape_platform_glfw)
  return()
endif()
find_program(DRAPE_XVFB_RUN xvfb-run)
set(DRAPE_VIEWER_ENV MESA_SHADER_CACHE_DISABLE=true OMP_WAIT_POLICY=passive LP_NUM_THREADS=2)

# No display: one clear line, exit 2 (needs no Xvfb).
add_test(NAME viewer.no_display
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/no_display.sh)
set_tests_properties(viewer.no_display PROPERTIES LABELS viewer TIMEOUT 60)

if(NOT DRAPE_XVFB_RUN)
  message(STATUS "drape: xvfb-run not found; window tests of the viewer are not registered")
  return()
endif()
set(_xvfb ${DRAPE_XVFB_RUN} -a -s "-screen 0 1280x720x24")

# Mouse / keyboard: grab-drag-release by camera ray, panels capture the mouse, camera, keys.
add_executable(drape_viewer_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer_input.cpp)
target_link_libraries(drape_viewer_tests PRIVATE drape_viewer drape_platform_glfw GTest::gtest_main drape_warnings)
add_test(NAME viewer.input COMMAND ${_xvfb} $<TARGET_FILE:drape_viewer_tests>)
# RESOURCE_LOCK xvfb (shared with tests/shots/): concurrent `xvfb-run -a` can race
# for one display number.
set_tests_properties(viewer.input PROPERTIES LABELS viewer TIMEOUT 300 RESOURCE_LOCK xvfb
  ENVIRONMENT "${DRAPE_VIEWER_ENV}")

# A few hundred frames in every mode (solve_modes(), as drape_list_modes prints them) on both CPU
# backends, without error: soaks, labelled long (scripts/test_long.sh runs them; viewer.input
# drives the same window loop in the first command). CTest reads the modes when it runs (run_modes.cmake), so a new mode
# gets its viewer runs with no edit here.
set(DRAPE_VIEWER_RUN_ENV ${DRAPE_VIEWER_ENV})
if(DRAPE_MESA_PRELOAD)
  list(APPEND DRAPE_VIEWER_RUN_ENV LD_PRELOAD=${DRAPE_MESA_PRELOAD})
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/run_modes.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/run_modes.cmake.gen @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/run_modes.cmake INPUT ${CMAKE_CURRENT_BINARY_DIR}/run_modes.cmake.gen)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/run_modes.cmake)

drape_preload_mesa(viewer.no_display viewer.input)
