# The drape executable. app/ by role:
#   cli/       the commands (run, bench, view, shot): they parse options and call the rest
#   viewer/    the viewer's frame loop, panels, actions and solver thread (drape_viewer)
#   render/    the OpenGL renderer, shaders, camera, CUDA-GL interop, PNG writing (drape_render)
#   platform/  the GL context and input: GLFW window, OSMesa off-screen buffer (drape_platform_*)
# Without DRAPE_VIEWER only the headless commands are built; stubs explain what is missing.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_library(drape_cli STATIC
  cli/scene_options.cpp
  cli/param_options.cpp
  cli/int_option.cpp
  cli/run_command.cpp
  cli/params_command.cpp
  cli/bench_command.cpp
  cli/report.cpp
  cli/progress.cpp
  cli/interrupt.cpp
)
target_include_directories(drape_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(drape_cli PROPERTIES UNITY_BUILD ${DRAPE_UNITY_BUILD})  # CLI11 once per batch
target_compile_definitions(drape_cli PRIVATE DRAPE_VERSION="${PROJECT_VERSION}"
  $<$<BOOL:${DRAPE_VIEWER}>:DRAPE_HAS_VIEWER=1>)
target_link_libraries(drape_cli PUBLIC drape_solver drape_io CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE drape_warnings)

add_executable(drape main.cpp)
target_link_libraries(drape PRIVATE drape_cli drape_warnings)
# The executable's own CLI11 files too; shot_command.cpp has a fail() of its own beside
# view_command.cpp's, so it is compiled alone.
set_target_properties(drape PROPERTIES UNITY_BUILD ${DRAPE_UNITY_BUILD})
set_source_files_properties(cli/shot_command.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The whole assets tree next to the executable (find_asset_dir, drape/assets.h): the example
# scenes name their meshes and colliders relative to themselves, so a copy must be complete.
add_custom_command(TARGET drape POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/assets $<TARGET_FILE_DIR:drape>/assets
  VERBATIM)

if(NOT DRAPE_VIEWER)
  target_sources(drape PRIVATE cli/no_view.cpp cli/no_shot.cpp)
  return()
endif()

# Shared by render/, platform/ and viewer/ (imported targets are visible below this folder).
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(DRAPE_IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(DRAPE_OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_library(DRAPE_STB_LIB stb REQUIRED)  # libstb-dev: the implementations are built in
set(DRAPE_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
foreach(_f imgui_impl_opengl3.cpp imgui_impl_glfw.cpp)
  if(NOT EXISTS ${DRAPE_IMGUI_BACKENDS}/${_f})
    message(FATAL_ERROR "drape viewer: ${DRAPE_IMGUI_BACKENDS}/${_f} missing (install libimgui-dev)")
  endif()
endforeach()
include(${PROJECT_SOURCE_DIR}/third_party/glad/glad.cmake)

add_subdirectory(render)
add_subdirectory(platform)
add_subdirectory(viewer)

target_sources(drape PRIVATE cli/view_command.cpp cli/shot_command.cpp cli/view_choice.cpp)
target_link_libraries(drape PRIVATE drape_viewer drape_platform_glfw drape_platform_osmesa)

