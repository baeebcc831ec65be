# Scene files and frame export: unit tests (tinyobjloader reads the OBJ sequences back). The
# end-to-end checks of drape run / shot with Pixar's USD library are in tests/cli/.
find_package(tinyobjloader REQUIRED)
add_executable(drape_export_tests test_scene_file.cpp test_export.cpp test_progress.cpp test_assets.cpp
  test_param_table.cpp)
target_link_libraries(drape_export_tests PRIVATE drape_io drape_cli tinyobjloader::tinyobjloader
  GTest::gtest_main drape_warnings)
target_compile_definitions(drape_export_tests PRIVATE DRAPE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  DRAPE_README="${PROJECT_SOURCE_DIR}/README.md")
gtest_discover_tests(drape_export_tests DISCOVERY_TIMEOUT 60)
