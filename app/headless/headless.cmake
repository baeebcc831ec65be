# Off-screen rendering through OSMesa (included by app/CMakeLists.txt when DRAPE_VIEWER is on):
#   drape_image    PNG read/write and the golden comparison (stb only: tests use it too)
#   drape_headless OSMesa platform + `drape shot`, on the viewer's own renderer and panels
find_package(PkgConfig REQUIRED)
pkg_check_modules(DRAPE_OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_library(DRAPE_STB_LIB NAMES stb REQUIRED)  # libstb-dev: the implementations are built in

add_library(drape_image STATIC ${CMAKE_CURRENT_LIST_DIR}/image.cpp)
target_include_directories(drape_image PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(drape_image PUBLIC drape_solver PRIVATE ${DRAPE_STB_LIB} drape_warnings)

add_library(drape_headless STATIC
  ${CMAKE_CURRENT_LIST_DIR}/osmesa_context.cpp
  ${CMAKE_CURRENT_LIST_DIR}/osmesa_platform.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shot_render.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shot_command.cpp
)
target_include_directories(drape_headless PUBLIC ${CMAKE_CURRENT_LIST_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drape_headless
  PUBLIC drape_render drape_glad drape_image drape_cli PkgConfig::DRAPE_OSMESA
  PRIVATE drape_warnings)

target_link_libraries(drape PRIVATE drape_headless)
