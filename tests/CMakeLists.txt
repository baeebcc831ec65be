find_package(GTest REQUIRED)
include(GoogleTest)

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

# The test oracle: the substep as the plain scalar loops of its definition
# (oracle/reference_solver.h), what the backends are compared with bit for bit. It reaches the
# solver's private headers (the CPU backends' state handling).
add_library(drape_oracle STATIC ${CMAKE_CURRENT_SOURCE_DIR}/oracle/reference_solver.cpp)
target_include_directories(drape_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
target_compile_options(drape_oracle PRIVATE -ffp-contract=off -fno-math-errno)
target_link_libraries(drape_oracle PUBLIC drape_solver PRIVATE drape_warnings)

# CLI tests: run the real executable with good and bad arguments.
add_test(NAME cli_tests
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh)
# Every parameter of the table out of its range, on the command line and in a scene file.
add_test(NAME cli_param_ranges
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/param_ranges.sh)
# The default scene stays draped on the sphere for 600 frames (default friction and thickness):
# a soak, labelled long (scripts/test_long.sh).
add_test(NAME cli_default_drape
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape> OMP_WAIT_POLICY=passive
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/default_drape.sh)
set_tests_properties(cli_default_drape PROPERTIES TIMEOUT 600 LABELS long)
# Out of memory under `ulimit -v` (exit 3, one line); not in the sanitizer stages.
add_test(NAME cli_memory_limit
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/memory_limit.sh)

# Fragments owned by the other parts of the project.
include(${CMAKE_CURRENT_SOURCE_DIR}/mesh_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cpu_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cuda_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/viewer_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/shot_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/stability_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/export_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/sanitizers.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/collision_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/tearing_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/drag_tests.cmake OPTIONAL)
