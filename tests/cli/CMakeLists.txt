# CLI tests: the real executable (and the asset generators) run from the shell with good and bad
# input, as a user would.

# The solve modes, one a line (solve_modes()): what the tests that loop over modes read.
add_executable(drape_list_modes ${CMAKE_CURRENT_SOURCE_DIR}/list_modes.cpp)
target_link_libraries(drape_list_modes PRIVATE drape_solver drape_warnings)

add_test(NAME cli_tests
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape> LIST_MODES=$<TARGET_FILE:drape_list_modes>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh)
# Every parameter of the table out of its range, on the command line and in a scene file.
add_test(NAME cli_param_ranges
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/param_ranges.sh)
# The default scene stays draped on the sphere for 600 frames (default friction and thickness):
# a soak, labelled long (scripts/test_long.sh).
add_test(NAME cli_default_drape
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape> OMP_WAIT_POLICY=passive
          bash ${CMAKE_CURRENT_SOURCE_DIR}/default_drape.sh)
set_tests_properties(cli_default_drape PROPERTIES TIMEOUT 600 LABELS long)
# Out of memory under `ulimit -v` (exit 3, one line); not in the sanitizer stages.
add_test(NAME cli_memory_limit
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/memory_limit.sh)

# The viewer-free CLI takes every committed asset (exit 0, one JSON object) and refuses bad
# meshes with exit 2 (mesh_cli_test.sh).
add_test(NAME mesh_cli
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/mesh_cli_test.sh ${PROJECT_SOURCE_DIR}/assets/meshes)

# A cloth larger than the memory limit gets one line naming its size, never a crash. Not in
# sanitizer builds: AddressSanitizer's shadow memory alone exceeds any `ulimit -v` that bites.
if(NOT DRAPE_SANITIZE)
  add_test(NAME out_of_memory_cli
    COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape> bash ${CMAKE_CURRENT_SOURCE_DIR}/oom_test.sh)
  set_tests_properties(out_of_memory_cli PROPERTIES LABELS stability SKIP_RETURN_CODE 77)
endif()

# The committed meshes are byte for byte what their generators make (stdlib Python only):
# scripts/gen_meshes.py (assets/meshes), gen_hostile_meshes.py (assets/meshes/stress),
# gen_colliders.py (assets/colliders).
find_program(DRAPE_ASSET_PYTHON NAMES python3 python)
if(DRAPE_ASSET_PYTHON)
  foreach(_kind mesh_assets stress_meshes collider_assets)
    add_test(NAME ${_kind}_reproducible
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${_kind}_test.sh ${DRAPE_ASSET_PYTHON} ${PROJECT_SOURCE_DIR})
  endforeach()
endif()

# drape run / shot end to end, read back with Pixar's USD library, ffmpeg and real signals
# (check_export.py, skipped where the venv has no usd-core).
find_package(Python3 COMPONENTS Interpreter)
add_test(NAME export.end_to_end
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape> OMP_WAIT_POLICY=passive
          MESA_SHADER_CACHE_DISABLE=true GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2
          DRAPE_ASSETS=${PROJECT_SOURCE_DIR}/assets
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_export.py)
set_tests_properties(export.end_to_end PROPERTIES LABELS export TIMEOUT 600 SKIP_RETURN_CODE 77)
