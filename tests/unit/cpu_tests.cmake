# CPU kernel tests: the vector kernels and the backends' fast paths against the scalar
# reference, bit for bit, on every SIMD target the machine supports (they include the
# solver's private headers).
add_executable(drape_cpu_tests
  ${CMAKE_CURRENT_LIST_DIR}/test_cpu_kernels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_cpu_contacts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_cpu_backends.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_stage_plan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_drag_dashpot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_tethers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_tiled_backends.cpp)
target_include_directories(drape_cpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
target_compile_options(drape_cpu_tests PRIVATE -ffp-contract=off)
target_compile_definitions(drape_cpu_tests PRIVATE DRAPE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(drape_cpu_tests PRIVATE drape_oracle drape_solver drape_io GTest::gtest_main drape_warnings)
gtest_discover_tests(drape_cpu_tests DISCOVERY_TIMEOUT 60)
