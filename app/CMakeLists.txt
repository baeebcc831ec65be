# The drape executable: headless commands always; the viewer and the OSMesa screenshot
# path where DRAPE_VIEWER is on (their fragments live with their sources).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_library(drape_cli STATIC
  cli/scene_options.cpp
  cli/run_command.cpp
  cli/bench_command.cpp
  cli/report.cpp
)
target_include_directories(drape_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drape_cli PUBLIC drape_solver drape_io CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE drape_warnings)

add_executable(drape main.cpp)
target_link_libraries(drape PRIVATE drape_cli drape_warnings)

# viewer.cmake defines drape_render (renderer + panels) and drape_viewer (GLFW platform,
# view command); headless.cmake defines drape_headless (OSMesa platform, shot command).
# Each links itself into drape. Without them, stubs explain what this build lacks.
if(DRAPE_VIEWER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.cmake)
else()
  target_sources(drape PRIVATE cli/no_view.cpp)
endif()
if(DRAPE_VIEWER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/headless/headless.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/headless/headless.cmake)
else()
  target_sources(drape PRIVATE cli/no_shot.cpp)
endif()
