# drape_solver: the model, coloring, plans, metrics and every backend. No GL, no window, no
# file formats: its headers (include/drape/) include only each other, never drape_io's
# (io/include/drape/; tests/layering/check_layering.sh checks).
add_library(drape_solver STATIC
  src/model.cpp
  src/grid.cpp
  src/cloth_shapes.cpp
  src/params.cpp
  src/param_table.cpp
  src/param_text.cpp
  src/coloring.cpp
  src/plan.cpp
  src/solve_modes.cpp
  src/tiling.cpp
  src/metrics.cpp
  src/pick.cpp
  src/simulation.cpp
  src/simulation_tear.cpp
  src/simulation_carry.cpp
  src/tearing.cpp
  src/factory.cpp
  src/cpu_info.cpp
  src/common/host_cloth.cpp
  src/common/host_contacts.cpp
  src/common/stage_plan.cpp
  src/air.cpp
  src/tethers.cpp
  src/collision.cpp
  src/collider_motion.cpp
  src/common/collider_frames.cpp
  src/collider_mesh.cpp
  src/collider_topology.cpp
  src/winding_number.cpp
  src/collider_surface.cpp
  src/scene_colliders.cpp
  src/cpu/cpu_solver.cpp
  src/cpu/thread_governor.cpp
  src/cpu/cpu_kernels.cpp
  src/cpu/cpu_jacobi.cpp
  src/cpu/jacobi_rows.cpp
  src/cpu/cpu_contacts.cpp
  src/cpu/contact_lists.cpp
)
target_include_directories(drape_solver
  PUBLIC include
  PRIVATE src)
# Google Highway: portable SIMD with runtime dispatch for the CPU kernels (cpu/cpu_kernels.cpp,
# cpu/cpu_jacobi.cpp, cpu/cpu_contacts.cpp).
find_package(hwy REQUIRED)
target_link_libraries(drape_solver PUBLIC OpenMP::OpenMP_CXX PRIVATE hwy::hwy drape_warnings)
# Bitwise determinism across backends needs the same float operations everywhere: no
# fused multiply-add contraction on the CPU (the default x86-64 target has none anyway).
# -fno-math-errno: sqrtf becomes one instruction (no errno branch); results are unchanged.
target_compile_options(drape_solver PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off -fno-math-errno>)

if(DRAPE_CUDA)
  # Unless the user names targets: sm_75 PTX runs on any card from Turing on (JIT); native
  # code for Hopper. Set before enable_language, which would
  # otherwise fill in the compiler's own default (sm_75 only with CUDA 13).
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES "75-virtual;90-real")
  endif()
  enable_language(CUDA)
  set(CMAKE_CUDA_STANDARD 17)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  find_package(CUDAToolkit REQUIRED)
  file(GLOB DRAPE_CUDA_SOURCES CONFIGURE_DEPENDS src/cuda/*.cu src/cuda/*.cpp)
  target_sources(drape_solver PRIVATE ${DRAPE_CUDA_SOURCES})
  target_compile_definitions(drape_solver PUBLIC DRAPE_HAS_CUDA=1)
  target_link_libraries(drape_solver PUBLIC CUDA::cudart_static)
  set_target_properties(drape_solver PROPERTIES
    CUDA_ARCHITECTURES "${CMAKE_CUDA_ARCHITECTURES}"
    CUDA_SEPARABLE_COMPILATION OFF)
  # Same float operations as the CPU backends (which build with -ffp-contract=off): no fused
  # multiply-add, IEEE division and square root, so the GPU reproduces serial bit for bit.
  # DRAPE_CUDA_FMAD=ON measures what contraction would change (docs/CUDA_NOTES.md).
  option(DRAPE_CUDA_FMAD "Let nvcc contract a*b+c into FMA (results then differ from serial)" OFF)
  if(DRAPE_CUDA_FMAD)
    target_compile_options(drape_solver PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--fmad=true>)
    target_compile_definitions(drape_solver PUBLIC DRAPE_CUDA_FMAD=1)
  else()
    target_compile_options(drape_solver PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--fmad=false>)
  endif()
  target_compile_options(drape_solver PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:-prec-div=true -prec-sqrt=true -ftz=false>)
endif()
