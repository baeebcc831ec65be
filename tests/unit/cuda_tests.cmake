# CUDA backend tests (tests/unit/test_cuda*.cpp; the CUDA benchmark is bench/cuda_bench.cpp).
# Built only with DRAPE_CUDA; without a device every test but the factory's skips with a message.
if(DRAPE_CUDA)
  add_executable(drape_cuda_tests
    ${CMAKE_CURRENT_LIST_DIR}/test_cuda_solver.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_cuda_api.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_cuda_meshes.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_cuda_collision.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_cuda_moving.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_cuda_drag.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_cuda_tearing.cpp)
  target_link_libraries(drape_cuda_tests PRIVATE drape_solver drape_io GTest::gtest_main drape_warnings)
  target_compile_definitions(drape_cuda_tests PRIVATE DRAPE_TEST_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  # One run per file: its files define helpers of the same names in their anonymous namespaces.
  set_target_properties(drape_cuda_tests PROPERTIES UNITY_BUILD OFF)
  gtest_discover_tests(drape_cuda_tests DISCOVERY_TIMEOUT 60)
endif()
