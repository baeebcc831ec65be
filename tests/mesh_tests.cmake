# Mesh tests: the OBJ loader, bad input, and every asset in every mode.
# Included from tests/CMakeLists.txt after find_package(GTest) and include(GoogleTest).
set(DRAPE_MESH_ASSETS ${CMAKE_CURRENT_LIST_DIR}/../assets/meshes)

add_executable(drape_mesh_tests
  ${CMAKE_CURRENT_LIST_DIR}/test_mesh_loader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_mesh_bad_input.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_obj_text_bad_input.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_mesh_assets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_mesh_coloring.cpp
  ${CMAKE_CURRENT_LIST_DIR}/edge_coloring.cpp)
target_compile_definitions(drape_mesh_tests PRIVATE DRAPE_ASSET_DIR="${DRAPE_MESH_ASSETS}")
target_link_libraries(drape_mesh_tests PRIVATE drape_io GTest::gtest_main drape_warnings)
gtest_discover_tests(drape_mesh_tests DISCOVERY_TIMEOUT 60)

# The viewer-free CLI takes every committed asset (exit 0, one JSON object) and refuses bad
# meshes with exit 2 (tests/mesh_cli_test.sh).
if(TARGET drape)
  add_test(NAME mesh_cli
    COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape>
            bash ${CMAKE_CURRENT_LIST_DIR}/mesh_cli_test.sh ${DRAPE_MESH_ASSETS})
endif()

# Not a test: the coloring / mode / hybrid-threshold study behind docs/BENCHMARKS.md (## Meshes).
add_executable(drape_mesh_study ${CMAKE_CURRENT_LIST_DIR}/mesh_coloring_study.cpp
  ${CMAKE_CURRENT_LIST_DIR}/edge_coloring.cpp)
target_link_libraries(drape_mesh_study PRIVATE drape_io drape_warnings)

# The committed assets are byte for byte what scripts/gen_meshes.py makes (stdlib Python only).
find_program(DRAPE_MESH_PYTHON NAMES python3 python)
if(DRAPE_MESH_PYTHON)
  add_test(NAME mesh_assets_reproducible
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/mesh_assets_test.sh ${DRAPE_MESH_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/..)
endif()

# Not a test: the tiled mode's convergence study behind docs/BENCHMARKS.md ("Tiled mode").
add_executable(drape_tiling_study ${CMAKE_CURRENT_LIST_DIR}/tiling_study.cpp)
target_link_libraries(drape_tiling_study PRIVATE drape_io drape_warnings)
