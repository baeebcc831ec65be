# The platform backends, side by side: each makes a GL 3.3 core context current and feeds input.
#   drape_platform_glfw    a window (GLFW and ImGui's GLFW backend)
#   drape_platform_osmesa  an off-screen buffer (OSMesa; input set by the caller)
add_library(drape_platform STATIC imgui_input.cpp frame_memory.cpp)
target_include_directories(drape_platform PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(drape_platform PUBLIC drape_solver PkgConfig::DRAPE_IMGUI PRIVATE drape_warnings)

add_library(drape_platform_glfw STATIC glfw_platform.cpp ${DRAPE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp)
set_source_files_properties(${DRAPE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(drape_platform_glfw PRIVATE /usr/include/imgui/backends)
target_link_libraries(drape_platform_glfw PUBLIC drape_platform glfw PRIVATE drape_warnings)

add_library(drape_platform_osmesa STATIC osmesa_platform.cpp)
target_link_libraries(drape_platform_osmesa PUBLIC drape_platform PRIVATE drape_glad PkgConfig::DRAPE_OSMESA
  drape_warnings)
