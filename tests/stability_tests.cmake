# Stability tests: every mode on the hostile meshes (assets/meshes/stress/), drags and jumps,
# every accepted parameter value, the soak, and out-of-memory handling.
# Included from tests/CMakeLists.txt after find_package(GTest) and include(GoogleTest).
add_executable(drape_stability_tests
  ${CMAKE_CURRENT_LIST_DIR}/test_stability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_soak.cpp)
target_link_libraries(drape_stability_tests PRIVATE drape_oracle drape_solver drape_io GTest::gtest_main drape_warnings)
target_compile_definitions(drape_stability_tests PRIVATE DRAPE_STRESS_DIR="${PROJECT_SOURCE_DIR}/assets/meshes/stress")
gtest_discover_tests(drape_stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stability)

# Not a test: the study behind docs/BENCHMARKS.md (## Stability).
add_executable(drape_stability_study ${CMAKE_CURRENT_LIST_DIR}/stability_study.cpp)
target_link_libraries(drape_stability_study PRIVATE drape_solver drape_io drape_warnings)

# The committed stress meshes are byte for byte what scripts/gen_hostile_meshes.py makes.
find_program(DRAPE_STRESS_PYTHON NAMES python3 python)
if(DRAPE_STRESS_PYTHON)
  add_test(NAME stress_meshes_reproducible
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/stress_meshes_test.sh ${DRAPE_STRESS_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/..)
endif()

# A cloth larger than the memory limit gets one line naming its size, never a crash. Not in
# sanitizer builds: AddressSanitizer's shadow memory alone exceeds any `ulimit -v` that bites.
if(TARGET drape AND NOT DRAPE_SANITIZE)
  add_test(NAME out_of_memory_cli
    COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape> bash ${CMAKE_CURRENT_LIST_DIR}/oom_test.sh)
  set_tests_properties(out_of_memory_cli PROPERTIES LABELS stability SKIP_RETURN_CODE 77)
endif()
