// Internal to the panels: each window in its own file, the helpers they share.
#pragma once

#include <imgui.h>

#include "viewer/panels.h"

namespace drape {

/// Widget rectangles by name (Panels::widget_rects).
using Rects = std::map<std::string, std::array<float, 4>>;

/// Labels of the panels' sliders sit right of them: this much room is kept for the longest
/// ("hybrid threshold"), so none is cut off.
constexpr float kLabelWidth = 122.0f;

/// The least height the Contacts and Files tabs get (pixels) when the Stats panel leaves less
/// (a small window): they then overlap Stats rather than shrink to nothing.
constexpr float kMinTabsHeight = 100.0f;

/// Appends an action of `kind` without arguments.
void emit(std::vector<Action>& out, Action::Kind kind);
/// Appends SetParams.
void emit_params(std::vector<Action>& out, const SimParams& p);
/// Appends Rebuild.
void emit_rebuild(std::vector<Action>& out, const SceneDesc& scene);
/// An ImGui colour from an Rgb.
ImU32 to_imgui(Rgb c);
/// Text in the disabled colour, wrapped at the panel's width.
void disabled_wrapped(const char* text);
/// The help overlay: every key and mouse action (F1 or ? shows and hides it, Esc closes it).
void help_overlay(UiState& ui, Rects& r);

/// The Solver panel: backend, mode, parameters, run buttons, view toggles.
void solver_panel(const Simulation& sim, const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r);
/// The Scene panel: what runs, a new grid or mesh, the sphere, pins, presets.
void scene_panel(const Simulation& sim, const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r);
/// The Contacts tab's rows: self-collision, friction, thickness, the colliders (move, remove,
/// add), within `room` pixels of window height (the collider list scrolls to fit).
void contacts_rows(const Simulation& sim, UiState& ui, float room, std::vector<Action>& out, Rects& r);
/// The Stats panel (read-only: it asks for nothing). Returns where it ends (y, pixels).
float stats_panel(const Simulation& sim, const Stats& stats, const UiState& ui);
/// The replay timeline bar: play / pause, the frame slider, memory used.
void timeline_panel(const Stats& stats, const UiState& ui, std::vector<Action>& out, Rects& r);
/// The Files tab's rows: open and save scene files, export the timeline as OBJ or USD.
void files_rows(const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r);
/// Contacts and Files as two tabs of one window at the bottom of the right column, below the
/// Stats panel (which ends at `top`): a 1280x720 window has room for one of them there.
void contacts_files_panel(const Simulation& sim, const Stats& stats, UiState& ui, float top, std::vector<Action>& out,
                          Rects& r);
/// The quit dialog (a modal): opened by ui.ask_quit, its Quit button emits Action::Quit.
void quit_dialog(const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r);
/// The pass view's legend: every pass's colour in solve order, the Jacobi tail marked, and
/// the slider that shows one pass at a time.
void pass_legend(const Simulation& sim, UiState& ui, Rects& r);
/// The Solver panel's wind rows (panels_wind.cpp): the air on or off, gusts, the wind's speed and
/// heading.
void wind_rows(const Simulation& sim, UiState& ui, std::vector<Action>& out, Rects& r);
/// The strain view's legend (panels_strain.cpp): the colour bar with its range in %, the
/// stretch now, and the slider that sets the range.
void strain_legend(const Stats& stats, UiState& ui, Rects& r);

}  // namespace drape
