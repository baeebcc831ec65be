# The OpenGL viewer. Included by app/CMakeLists.txt when DRAPE_VIEWER is on.
#   drape_render: renderer, panels, frame loop, glad, the ImGui OpenGL3 backend. No GLFW:
#                 the off-screen (OSMesa) path links it unchanged.
#   drape_viewer: the GLFW platform and the `drape view` command.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DRAPE_IMGUI REQUIRED IMPORTED_TARGET imgui)
find_library(DRAPE_STB_LIB stb REQUIRED)
find_path(DRAPE_STB_INCLUDE stb_image_write.h PATH_SUFFIXES stb REQUIRED)
include(${PROJECT_SOURCE_DIR}/third_party/glad/glad.cmake)

set(DRAPE_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
foreach(_f imgui_impl_opengl3.cpp imgui_impl_glfw.cpp)
  if(NOT EXISTS ${DRAPE_IMGUI_BACKENDS}/${_f})
    message(FATAL_ERROR "drape viewer: ${DRAPE_IMGUI_BACKENDS}/${_f} missing (install libimgui-dev)")
  endif()
endforeach()

# ImGui's OpenGL3 backend compiled here against glad: the copy prebuilt into libimgui.a
# loads GL through glX and fails under OSMesa (shared/TOOLCHAIN.md). Our object comes
# first on the link line, so the archive's member is never pulled in.
add_library(drape_imgui_gl3 STATIC ${DRAPE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_compile_definitions(drape_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(drape_imgui_gl3 PRIVATE -include glad/gl.h)
target_include_directories(drape_imgui_gl3 PUBLIC /usr/include/imgui/backends)
target_link_libraries(drape_imgui_gl3 PUBLIC drape_glad PkgConfig::DRAPE_IMGUI)

set(_drape_render_dir ${CMAKE_CURRENT_SOURCE_DIR}/render)
add_library(drape_render STATIC
  ${_drape_render_dir}/camera.cpp
  ${_drape_render_dir}/renderer.cpp
  ${_drape_render_dir}/scene_meshes.cpp
  ${_drape_render_dir}/shaders.cpp
  ${_drape_render_dir}/panels.cpp
  ${_drape_render_dir}/panels_stats.cpp
  ${_drape_render_dir}/viewer_app.cpp
  ${_drape_render_dir}/viewer_actions.cpp
  ${_drape_render_dir}/sim_runner.cpp
)
if(DRAPE_CUDA)
  # CUDA-GL interop: host code only (runtime API), so plain C++ against cudart.
  target_sources(drape_render PRIVATE ${_drape_render_dir}/gl_interop_cuda.cpp)
else()
  target_sources(drape_render PRIVATE ${_drape_render_dir}/gl_interop_none.cpp)
endif()
target_include_directories(drape_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${DRAPE_STB_INCLUDE})
target_compile_definitions(drape_render PRIVATE
  DRAPE_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(drape_render
  PUBLIC drape_solver drape_io drape_imgui_gl3 drape_glad PkgConfig::DRAPE_IMGUI Threads::Threads
  PRIVATE ${DRAPE_STB_LIB} drape_warnings)

add_library(drape_viewer STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/platform/glfw_platform.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/view_command.cpp
  ${DRAPE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
)
set_source_files_properties(${DRAPE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
  PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(drape_viewer PUBLIC drape_render drape_cli glfw PRIVATE drape_warnings)

target_link_libraries(drape PRIVATE drape_viewer)

# OBJ meshes next to the executable, so the Scene panel finds them from any working dir.
if(EXISTS ${PROJECT_SOURCE_DIR}/assets/meshes)
  add_custom_command(TARGET drape POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/assets/meshes
            $<TARGET_FILE_DIR:drape>/assets/meshes
    VERBATIM)
endif()
