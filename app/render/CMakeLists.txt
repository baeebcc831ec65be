# drape_image: RGBA images and their PNG / JPEG files (stb; the tests use it too).
# drape_render: the renderer, shaders, camera, CUDA-GL interop and the ImGui OpenGL3 backend.
# GL and PNG only: no window system, nothing of platform/ or viewer/.
add_library(drape_image STATIC image.cpp video.cpp)
target_include_directories(drape_image PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(drape_image PUBLIC drape_solver drape_io PRIVATE ${DRAPE_STB_LIB} drape_warnings)

# ImGui's OpenGL3 backend compiled here against glad: the copy prebuilt into Debian's
# libimgui.a dlopens libGL and loads through glXGetProcAddress, which fails under OSMesa
# ("Failed to initialize OpenGL loader!"). Our object comes first on the link line, so the
# archive's member is never pulled in.
add_library(drape_imgui_gl3 STATIC ${DRAPE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_compile_definitions(drape_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(drape_imgui_gl3 PRIVATE -include glad/gl.h)
target_include_directories(drape_imgui_gl3 PUBLIC /usr/include/imgui/backends)
target_link_libraries(drape_imgui_gl3 PUBLIC drape_glad PkgConfig::DRAPE_IMGUI)

add_library(drape_render STATIC camera.cpp collider_meshes.cpp renderer.cpp renderer_draw.cpp scene_meshes.cpp
  shaders.cpp renderer_strain.cpp renderer_wind.cpp strain_shaders.cpp strain_view.cpp wind_arrow.cpp)
if(DRAPE_CUDA)
  # CUDA-GL interop: host code only (runtime API), so plain C++ against cudart.
  target_sources(drape_render PRIVATE gl_interop_cuda.cpp)
else()
  target_sources(drape_render PRIVATE gl_interop_none.cpp)
endif()
target_include_directories(drape_render PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(drape_render
  PUBLIC drape_solver drape_image drape_imgui_gl3 drape_glad PkgConfig::DRAPE_IMGUI
  PRIVATE drape_warnings)
