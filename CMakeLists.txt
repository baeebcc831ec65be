cmake_minimum_required(VERSION 3.25)
project(drape VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Defaults follow what this machine has: CUDA where nvcc is found, the viewer where GLFW is.
include(CheckLanguage)
check_language(CUDA)
if(CMAKE_CUDA_COMPILER)
  set(_drape_cuda_default ON)
else()
  set(_drape_cuda_default OFF)
endif()
find_package(glfw3 3.3 QUIET)
if(glfw3_FOUND)
  set(_drape_viewer_default ON)
else()
  set(_drape_viewer_default OFF)
endif()
option(DRAPE_CUDA "Build the CUDA backend" ${_drape_cuda_default})
option(DRAPE_VIEWER "Build the OpenGL viewer and the OSMesa screenshot path" ${_drape_viewer_default})
option(DRAPE_TESTS "Build the tests" ON)
message(STATUS "drape: CUDA=${DRAPE_CUDA} VIEWER=${DRAPE_VIEWER} TESTS=${DRAPE_TESTS}")

# Sanitizer and fuzzing builds (scripts/test.sh; docs/SANITIZERS.md): with clang,
# -DDRAPE_SANITIZE=address,undefined or =thread instruments everything; DRAPE_FUZZ adds the
# libFuzzer targets of tests/fuzz (coverage instrumentation everywhere: the suite runs slower).
set(DRAPE_SANITIZE "" CACHE STRING "Build with -fsanitize=<list>, e.g. address,undefined or thread")
option(DRAPE_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(DRAPE_SANITIZE)
  add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-fsanitize=${DRAPE_SANITIZE}>
                      $<$<COMPILE_LANGUAGE:C,CXX>:-fno-sanitize-recover=all>
                      $<$<COMPILE_LANGUAGE:C,CXX>:-fno-omit-frame-pointer> $<$<COMPILE_LANGUAGE:C,CXX>:-g>)
  add_link_options(-fsanitize=${DRAPE_SANITIZE})
endif()
if(DRAPE_FUZZ)
  add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-fsanitize=fuzzer-no-link>)
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# Warnings for our own targets only.
add_library(drape_warnings INTERFACE)
target_compile_options(drape_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wshadow -Wno-unused-parameter>)

add_subdirectory(solver)
add_subdirectory(app)
if(DRAPE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
