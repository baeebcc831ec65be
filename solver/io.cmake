# drape_io: reads cloth meshes from files (Wavefront OBJ through Debian's tinyobjloader) and
# builds scenes (src/scene.cpp: a scene's cloth may be such a mesh). Kept apart from
# drape_solver so the solver and its GPU backend have no file-format deps.
find_package(tinyobjloader REQUIRED)
file(GLOB DRAPE_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
add_library(drape_io STATIC ${DRAPE_IO_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/src/scene.cpp)
target_include_directories(drape_io
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(drape_io
  PUBLIC drape_solver
  PRIVATE tinyobjloader::tinyobjloader drape_warnings)
