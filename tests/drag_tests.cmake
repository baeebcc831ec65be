# The mouse drag's study behind tunables.h kDragSpeed (not a test; docs/BENCHMARKS.md "Drag").
add_executable(drape_drag_study ${CMAKE_CURRENT_LIST_DIR}/drag_study.cpp)
target_link_libraries(drape_drag_study PRIVATE drape_solver drape_io drape_warnings)

# A hard drag let go, dragged off-screen: the cloth is never thrown up (tests/ui/drag_release_tests.cpp).
if(TARGET drape_viewer AND TARGET drape_platform_osmesa)
  add_executable(drape_drag_ui_tests ${CMAKE_CURRENT_LIST_DIR}/ui/drag_release_tests.cpp)
  target_link_libraries(drape_drag_ui_tests PRIVATE drape_viewer drape_platform_osmesa GTest::gtest_main
    drape_warnings)
  gtest_discover_tests(drape_drag_ui_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ui ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;LP_NUM_THREADS=2;GALLIUM_DRIVER=llvmpipe;OMP_WAIT_POLICY=passive")
endif()
