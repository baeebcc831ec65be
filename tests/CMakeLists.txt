# The tests, by kind: unit/ (GoogleTest suites), cli/ (the real executable from the shell),
# shots/ (golden screenshots), ui/ (the ImGui panels off screen), viewer/ (the real window),
# fuzz/ (corpus replays; libFuzzer targets with DRAPE_FUZZ), sanitizers/ (canaries), layering/
# (which library may include which). The study programs and benches are in bench/. Every
# folder is added here: a missing one is an error.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every target made below is a unity build unless DRAPE_UNITY_BUILD is off (the top CMakeLists).
set(CMAKE_UNITY_BUILD ${DRAPE_UNITY_BUILD})

# Every test program lands in <build>/tests (scripts and docs name them there).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The test oracle: the substep as the plain scalar loops of its definition
# (oracle/reference_solver.h), what the backends are compared with bit for bit. It reaches the
# solver's private headers (the CPU backends' state handling).
add_library(drape_oracle STATIC ${CMAKE_CURRENT_SOURCE_DIR}/oracle/reference_solver.cpp)
target_include_directories(drape_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
target_compile_options(drape_oracle PRIVATE -ffp-contract=off -fno-math-errno)
target_link_libraries(drape_oracle PUBLIC drape_solver PRIVATE drape_warnings)

# Under AddressSanitizer the GL tests preload Mesa's driver (sanitizers/mesa_preload.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/mesa_preload.cmake)

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(shots)
add_subdirectory(ui)
add_subdirectory(viewer)
add_subdirectory(fuzz)
add_subdirectory(sanitizers)
add_subdirectory(layering)
