# Unit tests: GoogleTest suites, one binary per area (each *_tests.cmake here builds one).

# Core solver tests (CPU backends).
add_executable(drape_tests
  test_model.cpp
  test_coloring.cpp
  test_plan.cpp
  test_tiling.cpp
  test_solver.cpp
  test_determinism.cpp
  test_interaction.cpp
  test_drag_bad_input.cpp
  test_drag.cpp
  test_air.cpp
  test_collider_carry.cpp
)
target_link_libraries(drape_tests PRIVATE drape_solver drape_io GTest::gtest_main drape_warnings)
target_compile_definitions(drape_tests PRIVATE DRAPE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(drape_tests DISCOVERY_TIMEOUT 60)

include(${CMAKE_CURRENT_LIST_DIR}/mesh_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/cpu_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/cuda_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/stability_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/export_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/collision_tests.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/tearing_tests.cmake)
