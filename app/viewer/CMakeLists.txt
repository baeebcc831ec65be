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
target_link_libraries(drape_viewer
  PUBLIC drape_render drape_platform drape_io Threads::Threads
  PRIVATE drape_warnings)
