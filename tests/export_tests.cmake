# Scene files and frame export: unit tests (tinyobjloader reads the OBJ sequences back) and the
# end-to-end checks of drape run / shot with Pixar's USD library, ffmpeg and real signals
# (tests/export/check_export.py, skipped where the venv has no usd-core).
find_package(tinyobjloader REQUIRED)
add_executable(drape_export_tests test_scene_file.cpp test_export.cpp test_progress.cpp test_assets.cpp
  test_param_table.cpp)
target_link_libraries(drape_export_tests PRIVATE drape_io drape_cli tinyobjloader::tinyobjloader
  GTest::gtest_main drape_warnings)
target_compile_definitions(drape_export_tests PRIVATE DRAPE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  DRAPE_README="${PROJECT_SOURCE_DIR}/README.md")
gtest_discover_tests(drape_export_tests DISCOVERY_TIMEOUT 60)

find_package(Python3 COMPONENTS Interpreter)
add_test(NAME export.end_to_end
  COMMAND ${CMAKE_COMMAND} -E env DRAPE_BIN=$<TARGET_FILE:drape> OMP_WAIT_POLICY=passive
          MESA_SHADER_CACHE_DISABLE=true GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2
          DRAPE_ASSETS=${PROJECT_SOURCE_DIR}/assets
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/export/check_export.py)
set_tests_properties(export.end_to_end PROPERTIES LABELS export TIMEOUT 600 SKIP_RETURN_CODE 77)
