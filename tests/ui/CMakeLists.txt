# UI tests: the ImGui panels driven through io.MousePos / io.MouseDown on the off-screen platform,
# compared with goldens (golden/) by the screenshot tests' image library. Only where the viewer
# and the OSMesa platform are built.
if(NOT TARGET drape_platform_osmesa)
  return()
endif()

add_executable(drape_ui_tests ${CMAKE_CURRENT_SOURCE_DIR}/ui_tests.cpp)
target_link_libraries(drape_ui_tests PRIVATE drape_viewer drape_platform_osmesa drape_test_image
  GTest::gtest_main drape_warnings)
target_compile_definitions(drape_ui_tests PRIVATE
  DRAPE_UI_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  DRAPE_UI_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  DRAPE_UI_OUT_DIR="${CMAKE_BINARY_DIR}/ui")
gtest_discover_tests(drape_ui_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS ui ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=2;GALLIUM_DRIVER=llvmpipe;OMP_WAIT_POLICY=passive")

# The strain view (its colours per triangle, the Solver panel's checkbox, the key, the legend) and
# the wind controls (their effect on the cloth, no energy of their own, the arrow) and a collider
# dragged under a resting cloth (carried by friction at a bounded speed).
add_executable(drape_view_controls_tests ${CMAKE_CURRENT_SOURCE_DIR}/strain_view_tests.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/wind_controls_tests.cpp ${CMAKE_CURRENT_SOURCE_DIR}/collider_carry_tests.cpp)
target_link_libraries(drape_view_controls_tests PRIVATE drape_viewer drape_platform_osmesa GTest::gtest_main
  drape_warnings)
# The carry test's scene is the unit tests' (tests/unit/moving_scenes.h).
target_include_directories(drape_view_controls_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
gtest_discover_tests(drape_view_controls_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS ui ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=2;GALLIUM_DRIVER=llvmpipe;OMP_WAIT_POLICY=passive")

# A hard drag let go, dragged off-screen, a box added under a resting cloth and self-collision
# switched on over one: the cloth is never thrown up.
add_executable(drape_drag_ui_tests ${CMAKE_CURRENT_SOURCE_DIR}/drag_release_tests.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rest_pop_tests.cpp)
target_link_libraries(drape_drag_ui_tests PRIVATE drape_viewer drape_platform_osmesa GTest::gtest_main
  drape_warnings)
# The self-collision test's two cloths are the unit tests' (tests/unit/layered_cloths.h).
target_include_directories(drape_drag_ui_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
gtest_discover_tests(drape_drag_ui_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS ui ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=2;GALLIUM_DRIVER=llvmpipe;OMP_WAIT_POLICY=passive")
