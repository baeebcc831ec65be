# Tearing (solver/src/tearing.h): the split itself and simulations through a tear, on every
# mode and CPU backend (and CUDA where there is a device). Reaches the solver's private header.
add_executable(drape_tearing_tests ${CMAKE_CURRENT_LIST_DIR}/test_tearing.cpp)
target_include_directories(drape_tearing_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/src ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(drape_tearing_tests PRIVATE drape_solver drape_io GTest::gtest_main drape_warnings)
target_compile_definitions(drape_tearing_tests PRIVATE DRAPE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(drape_tearing_tests DISCOVERY_TIMEOUT 60)
