# Screenshot tests: golden images rendered off-screen by OSMesa, `drape shot` bad input and the
# real-window smoke test under Xvfb (the UI tests that click the panels are in tests/ui/). Only
# where the viewer and the OSMesa platform are built.
if(NOT TARGET drape_platform_osmesa)
  return()
endif()

set(DRAPE_SHOT_DIR ${CMAKE_CURRENT_SOURCE_DIR})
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
drape_preload_mesa(shot.smoke_view)
