# drape_viewer: the frame loop (ViewerApp), panels, actions, the solver thread and stills, on
# any platform (platform.h) and the renderer. No GL calls of its own, no window system.
add_library(drape_viewer STATIC
  viewer_app.cpp
  viewer_actions.cpp
  viewer_colliders.cpp
  viewer_timeline.cpp
  panels.cpp
  panels_scene.cpp
  panels_stats.cpp
  panels_contacts.cpp
  panels_overlay.cpp
  panels_strain.cpp
  panels_wind.cpp
  panels_files.cpp
  panels_help.cpp
  presets.cpp
  replay.cpp
  sim_runner.cpp
  still.cpp
)
# A unity build: its files share ImGui's and the solver's headers (no numerics of its own).
set_target_properties(drape_viewer PROPERTIES UNITY_BUILD ${DRAPE_UNITY_BUILD})
target_link_libraries(drape_viewer
  PUBLIC drape_render drape_platform drape_io Threads::Threads
  PRIVATE drape_warnings)
