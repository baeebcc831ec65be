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
# Looking for nvcc takes a while (it compiles a test project): skipped when DRAPE_CUDA is given.
include(CheckLanguage)
if(NOT DEFINED DRAPE_CUDA)
  check_language(CUDA)
endif()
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
# The Python module (python/) where nanobind is found for the Python at hand (the one given
# as Python3_EXECUTABLE or Python_EXECUTABLE: scripts/setup.sh's .venv has it), except in the
# sanitizer and fuzz builds (an instrumented extension needs its runtime preloaded into Python).
set(_drape_python_default OFF)
if(NOT DRAPE_SANITIZE AND NOT DRAPE_FUZZ)
  if(NOT Python_EXECUTABLE AND Python3_EXECUTABLE)
    set(Python_EXECUTABLE "${Python3_EXECUTABLE}")
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                    OUTPUT_VARIABLE _drape_nanobind_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE _drape_nanobind_rc ERROR_QUIET)
    if(_drape_nanobind_rc EQUAL 0)
      set(_drape_python_default ON)
    endif()
  endif()
endif()
option(DRAPE_CUDA "Build the CUDA backend" ${_drape_cuda_default})
option(DRAPE_VIEWER "Build the OpenGL viewer and the OSMesa screenshot path" ${_drape_viewer_default})
option(DRAPE_PYTHON "Build the Python module (nanobind)" ${_drape_python_default})
option(DRAPE_TESTS "Build the tests" ON)
# The study programs and benches of bench/ (with the tests): the sanitizer builds leave them out,
# as nothing there runs them.
option(DRAPE_BENCH "Build the study programs and benchmarks (bench/) with the tests" ON)
# Unity builds (several sources per compiler run) for the tests and the CLI: each of their files
# spends most of its compile on what it shares with the others (GoogleTest, CLI11, the solver's
# headers), so one run per batch builds them in a fraction of the time (docs/BENCHMARKS.md, "The
# test commands"). The viewer's files join too; the solver's and io's own sources stay one per run
# (their numerics are not to depend on build settings). Off: one run per file.
option(DRAPE_UNITY_BUILD "Unity builds for the tests, the CLI and the viewer" ON)
message(STATUS "drape: CUDA=${DRAPE_CUDA} VIEWER=${DRAPE_VIEWER} PYTHON=${DRAPE_PYTHON} TESTS=${DRAPE_TESTS}")
# The module links the same static libraries as the executable, so they are built position
# independent; -fno-semantic-interposition keeps the compiler inlining and optimising across
# their own global functions as it does for an executable (no library of ours is interposed).
if(DRAPE_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-semantic-interposition>)
endif()

# Sanitizer and fuzzing builds (scripts/test.sh; docs/SANITIZERS.md): with clang,
# -DDRAPE_SANITIZE=address,undefined or =thread instruments everything; DRAPE_FUZZ adds the
# libFuzzer targets of tests/fuzz (coverage instrumentation everywhere: the suite runs slower).
set(DRAPE_SANITIZE "" CACHE STRING "Build with -fsanitize=<list>, e.g. address,undefined or thread")
option(DRAPE_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(DRAPE_SANITIZE)
  add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-fsanitize=${DRAPE_SANITIZE}>
                      $<$<COMPILE_LANGUAGE:C,CXX>:-fno-sanitize-recover=all>
                      $<$<COMPILE_LANGUAGE:C,CXX>:-fno-omit-frame-pointer>)
  # File and line in every report (inlined frames included) at a fraction of full debug
  # information's compile and link time (docs/BENCHMARKS.md, The test commands).
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-gline-tables-only>)
  else()
    add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-g1>)
  endif()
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
add_subdirectory(io)  # drape_io: file formats, on top of drape_solver (never the reverse)
add_subdirectory(app)
if(DRAPE_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(DRAPE_BENCH)
    add_subdirectory(bench)  # the study programs and benches (not tests), built with them
  endif()
endif()
# After tests/: its pytest suite uses the image tool defined there.
if(DRAPE_PYTHON)
  add_subdirectory(python)
endif()
