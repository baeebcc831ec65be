# Mesh tests: the OBJ loader, bad input, and every asset in every mode.
# Included from tests/unit/CMakeLists.txt.
set(DRAPE_MESH_ASSETS ${PROJECT_SOURCE_DIR}/assets/meshes)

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
