# Screenshot tests: golden images rendered off-screen by OSMesa, `drape shot` bad input, UI
# tests that click the ImGui panels, and the real-window smoke test under Xvfb. Only where the
# viewer and the OSMesa platform are built.
if(NOT TARGET drape_platform_osmesa)
  return()
endif()

set(DRAPE_SHOT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shots)
set(DRAPE_SHOT_OUT ${CMAKE_BINARY_DIR}/shots)
# Goldens belong to llvmpipe (softpipe differs in pixels); its shader cache is kept out of
# $HOME, and its thread count fixed (results do not depend on it, the 2-core CI does).
# OMP_WAIT_POLICY=passive: with llvmpipe's threads and a parallel ctest on 2 cores, spinning
# OpenMP barriers made one omp shot take 43 s instead of 0.9 s (same PNG bytes either way).
set(DRAPE_SHOT_ENV
  GALLIUM_DRIVER=llvmpipe
  MESA_SHADER_CACHE_DISABLE=true
  LP_NUM_THREADS=2
  OMP_NUM_THREADS=2
  OMP_WAIT_POLICY=passive)
# The cloth's front colour, kClothFront in app/render/renderer.h: the smoke test's probe.
set(DRAPE_CLOTH_RGB "0.20 0.45 0.85")

# Reading PNGs and the golden comparison policy: test code, not part of drape.
add_library(drape_test_image STATIC ${DRAPE_SHOT_DIR}/image_compare.cpp)
target_include_directories(drape_test_image PUBLIC ${DRAPE_SHOT_DIR})
target_link_libraries(drape_test_image PUBLIC drape_image PRIVATE ${DRAPE_STB_LIB} drape_warnings)

add_executable(drape_image_tool ${DRAPE_SHOT_DIR}/image_tool.cpp)
target_link_libraries(drape_image_tool PRIVATE drape_test_image drape_warnings)

# One test per golden case (tests/shots/cases.txt), so ctest -j runs them side by side; run
# from the source root, so a case names files (colliders) as a user would there.
file(STRINGS ${DRAPE_SHOT_DIR}/cases.txt _drape_cases REGEX "^[a-z]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DRAPE_SHOT_DIR}/cases.txt)
foreach(_line IN LISTS _drape_cases)
  string(REGEX REPLACE "[ \t]+" ";" _args "${_line}")
  list(POP_FRONT _args _name)
  add_test(NAME shot.${_name}
    COMMAND ${CMAKE_COMMAND} -E env ${DRAPE_SHOT_ENV}
            DRAPE_BIN=$<TARGET_FILE:drape> IMAGE_TOOL=$<TARGET_FILE:drape_image_tool>
            GOLDEN_DIR=${DRAPE_SHOT_DIR}/golden OUT_DIR=${DRAPE_SHOT_OUT}
            bash ${DRAPE_SHOT_DIR}/run_shot.sh ${_name} ${_args}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(shot.${_name} PROPERTIES LABELS shot TIMEOUT 120)
endforeach()

add_test(NAME shot.bad_input
  COMMAND ${CMAKE_COMMAND} -E env ${DRAPE_SHOT_ENV}
          DRAPE_BIN=$<TARGET_FILE:drape> OUT_DIR=${DRAPE_SHOT_OUT}
          bash ${DRAPE_SHOT_DIR}/bad_input.sh)
set_tests_properties(shot.bad_input PROPERTIES LABELS shot TIMEOUT 120)

# The GLFW window under Xvfb (skipped, exit 77, where xvfb-run is missing). The probe is the
# renderer's cloth front colour (kClothFront in app/render/renderer.h).
add_test(NAME shot.smoke_view
  COMMAND ${CMAKE_COMMAND} -E env ${DRAPE_SHOT_ENV}
          DRAPE_BIN=$<TARGET_FILE:drape> IMAGE_TOOL=$<TARGET_FILE:drape_image_tool>
          OUT_DIR=${DRAPE_SHOT_OUT} "CLOTH_RGB=${DRAPE_CLOTH_RGB}"
          bash ${DRAPE_SHOT_DIR}/smoke_view.sh)
# RESOURCE_LOCK: concurrent `xvfb-run -a` can race for one display number; other Xvfb tests
# should take the same lock.
set_tests_properties(shot.smoke_view PROPERTIES LABELS shot TIMEOUT 300 SKIP_RETURN_CODE 77
  RESOURCE_LOCK xvfb)

# UI tests: ImGui driven through io.MousePos / io.MouseDown on the off-screen platform.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/ui_tests.cpp)
  add_executable(drape_ui_tests ${CMAKE_CURRENT_SOURCE_DIR}/ui/ui_tests.cpp)
  target_link_libraries(drape_ui_tests PRIVATE drape_viewer drape_platform_osmesa drape_test_image
    GTest::gtest_main drape_warnings)
  target_compile_definitions(drape_ui_tests PRIVATE
    DRAPE_UI_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/ui/golden"
    DRAPE_UI_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
    DRAPE_UI_OUT_DIR="${CMAKE_BINARY_DIR}/ui")
  gtest_discover_tests(drape_ui_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ui ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=2;GALLIUM_DRIVER=llvmpipe;OMP_WAIT_POLICY=passive")
endif()

# The strain view (its colours per triangle, the Solver panel's checkbox, the key, the legend) and
# the wind controls (their effect on the cloth, no energy of their own, the arrow) and a collider
# dragged under a resting cloth (carried by friction at a bounded speed).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/strain_view_tests.cpp)
  add_executable(drape_view_controls_tests ${CMAKE_CURRENT_SOURCE_DIR}/ui/strain_view_tests.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/ui/wind_controls_tests.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ui/collider_carry_tests.cpp)
  target_link_libraries(drape_view_controls_tests PRIVATE drape_viewer drape_platform_osmesa GTest::gtest_main
    drape_warnings)
  gtest_discover_tests(drape_view_controls_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ui ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=2;GALLIUM_DRIVER=llvmpipe;OMP_WAIT_POLICY=passive")
endif()
