# Stability tests: every mode on the hostile meshes (assets/meshes/stress/), drags and jumps,
# every accepted parameter value and the soak (out-of-memory handling is in tests/cli/).
# Included from tests/unit/CMakeLists.txt.
add_executable(drape_stability_tests
  ${CMAKE_CURRENT_LIST_DIR}/test_stability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_soak.cpp)
target_link_libraries(drape_stability_tests PRIVATE drape_oracle drape_solver drape_io GTest::gtest_main drape_warnings)
target_compile_definitions(drape_stability_tests PRIVATE DRAPE_STRESS_DIR="${PROJECT_SOURCE_DIR}/assets/meshes/stress")
gtest_discover_tests(drape_stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stability)
