# drape_io: file formats. Reads cloth meshes (Wavefront OBJ through Debian's tinyobjloader) and
# scene files (JSON through nlohmann-json), builds scenes (src/scene.cpp: a scene's cloth may be
# such a mesh), writes files atomically and exports frames (OBJ sequences, USD stages). Kept
# apart from drape_solver so the solver and its GPU backend have no file-format deps.
#
# What io may include: its own headers (include/drape/, public; src/, private: "obj_text.h"),
# the solver's public headers (solver/include/drape/, through drape_solver), nlohmann-json,
# tinyobjloader and the standard library. Never the solver's private src/ (drape_solver keeps it
# PRIVATE, so an io file naming "common/..." or "tearing.h" does not compile), nor app/. The
# direction is one way: nothing under solver/ includes an io header (tests/layering/check_layering.sh,
# the layering test, fails on either).
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
file(GLOB DRAPE_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(drape_io STATIC ${DRAPE_IO_SOURCES})
target_include_directories(drape_io
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# nlohmann-json is public: drape/report.h and scene_from_json take its documents.
target_link_libraries(drape_io
  PUBLIC drape_solver nlohmann_json::nlohmann_json
  PRIVATE tinyobjloader::tinyobjloader drape_warnings)
# The source tree's assets, the last place find_asset_dir() looks (drape/assets.h).
target_compile_definitions(drape_io PRIVATE DRAPE_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
