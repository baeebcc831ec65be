# Study programs and benchmarks: not tests. Each measures something docs/BENCHMARKS.md reports
# (the section named beside it) and prints its table; built with the tests (DRAPE_TESTS), into
# <build>/bench. Some time the solver's stages directly and so see its private headers.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(DRAPE_TEST_HELPERS ${PROJECT_SOURCE_DIR}/tests/unit)

# Interpenetration off vs on, hash cost per substep, SDF vs exact queries (## Self-collision).
# Its scenes are the collision tests' (tests/unit/collision_scenes.h).
add_executable(drape_collision_study collision_study.cpp)
target_include_directories(drape_collision_study PRIVATE ${PROJECT_SOURCE_DIR}/solver/src ${DRAPE_TEST_HELPERS})
target_link_libraries(drape_collision_study PRIVATE drape_io drape_warnings)

# Per-target kernel timings and the arithmetic floor ("CPU kernels").
find_package(hwy REQUIRED)
add_executable(drape_cpu_study cpu_kernel_study.cpp)
# Highway's foreach_target re-includes the file itself (HWY_TARGET_INCLUDE), by its bare name.
target_include_directories(drape_cpu_study PRIVATE ${PROJECT_SOURCE_DIR}/solver/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(drape_cpu_study PRIVATE -ffp-contract=off -fno-math-errno)
target_link_libraries(drape_cpu_study PRIVATE drape_solver hwy::hwy drape_warnings)

# The coloring / mode / hybrid-threshold study (## Meshes), with the tests' Misra-Gries coloring.
add_executable(drape_mesh_study mesh_coloring_study.cpp ${DRAPE_TEST_HELPERS}/edge_coloring.cpp)
target_include_directories(drape_mesh_study PRIVATE ${DRAPE_TEST_HELPERS})
target_link_libraries(drape_mesh_study PRIVATE drape_io drape_warnings)

# The tiled mode's convergence ("Tiled mode").
add_executable(drape_tiling_study tiling_study.cpp)
target_link_libraries(drape_tiling_study PRIVATE drape_io drape_warnings)

# Every mode on the hostile meshes, drapes and jumps (## Stability).
add_executable(drape_stability_study stability_study.cpp)
target_link_libraries(drape_stability_study PRIVATE drape_solver drape_io drape_warnings)

# What a tear event costs at 100x100 and 200x200 ("Tearing").
add_executable(drape_tearing_study tearing_study.cpp)
target_include_directories(drape_tearing_study PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
target_link_libraries(drape_tearing_study PRIVATE drape_solver drape_warnings)

# The CUDA backend's frame times by mode, variant and tile size (scripts/gpu_check.sh).
if(DRAPE_CUDA)
  add_executable(drape_cuda_bench cuda_bench.cpp)
  target_link_libraries(drape_cuda_bench PRIVATE drape_solver drape_warnings)
endif()

# The mouse drag's study behind tunables.h kDragSpeed (docs/BENCHMARKS.md, "Drag speed").
add_executable(drape_drag_study drag_study.cpp)
target_link_libraries(drape_drag_study PRIVATE drape_solver drape_io drape_warnings)
