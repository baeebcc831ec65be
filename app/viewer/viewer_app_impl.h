// ViewerApp's state, shared by viewer_app.cpp (frame loop, input) and viewer_actions.cpp
// (applying the panels' actions). Internal to drape_render.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drape/export.h"
#include "render/renderer.h"
#include "viewer/panels.h"
#include "viewer/replay.h"
#include "viewer/sim_runner.h"
#include "viewer/viewer_app.h"

namespace drape {

/// Mouse interaction waiting for the solver to be idle (applied in this order).
struct PendingPointer {
    bool grab = false;         ///< try to grab along grab_ray
    Ray grab_ray;              ///< ray of the press
    bool drag = false;         ///< move the held particle along drag_ray (latest wins)
    Ray drag_ray;              ///< ray of the latest motion
    bool release = false;      ///< let go
    bool pin_on_release = false;  ///< ... leaving the particle pinned where it is
    bool toggle_pin = false;   ///< pin or unpin the particle under pin_ray (a Ctrl+click)
    Ray pin_ray;               ///< ray of that click
    bool attach = false;       ///< attach the particle under attach_ray to the chosen collider (an Alt+click)
    Ray attach_ray;            ///< ray of that click
};

/// Everything ViewerApp owns and tracks between frames.
struct ViewerApp::Impl {
    Platform& platform;                  ///< context and input
    std::unique_ptr<Simulation> sim;     ///< the cloth (touched only while the runner is idle)
    ViewerConfig config;                 ///< how we run
    Renderer renderer;                   ///< scene + ImGui drawing
    Panels panels;                       ///< Solver, Scene, Stats
    UiState ui;                          ///< panel state, view toggles, camera
    Stats stats;                         ///< what the Stats panel shows
    int cloth_topology = 0;              ///< the Simulation::topology_version() the renderer drew
    std::unique_ptr<SimRunner> runner;   ///< worker thread (or inline in lockstep)
    Replay replay;                       ///< the timeline's frames (the runner records while busy)
    std::string error;                   ///< first hard failure
    bool quit = false;                   ///< Esc was pressed in the plain view, or Quit in its dialog
    Pins built_pins = Pins::None;        ///< the pins the running cloth was built with (ui.scene's then)
    std::vector<int> built_pin_list;     ///< ... and their list
    bool timeline_exported = false;      ///< the timeline's frames were exported since the last one recorded
    bool imgui_context = false;          ///< ImGui::CreateContext done
    bool platform_imgui = false;         ///< platform's ImGui side installed

    InputState prev_input;               ///< last frame's input (edges, motion deltas)
    bool left_grabbing = false;          ///< left button holds (or is trying to hold) the cloth
    bool left_orbiting = false;          ///< left button missed the cloth: it orbits instead
    bool ctrl_press = false;             ///< left press with Ctrl: a pin toggle, or a drag once it moves
    Ray ctrl_press_ray;                  ///< where that press was
    bool right_active = false;           ///< right drag started over the scene: orbit
    bool middle_active = false;          ///< middle drag started over the scene: pan
    float grab_t = 0.0f;                 ///< depth of the held particle along the ray
    PendingPointer pointer;              ///< mouse work waiting for an idle solver
    std::vector<Action> actions;         ///< panel / key work waiting for an idle solver

    double last_time = 0.0;              ///< platform time of the last frame
    double owed_frames = 0.0;            ///< real-time frames not yet simulated
    int step_requests = 0;               ///< single steps asked for while paused
    double window_start = 0.0;           ///< start of the sim-frames-per-second window
    long long window_frames = 0;         ///< frames simulated in that window
    double last_stretch_time = -1.0;     ///< when the stretch error was last measured
    std::vector<Vec3> host_x;            ///< host copy of positions (host upload path)
    std::vector<Vec3> host_n;            ///< host copy of normals (host upload path)

    /// Takes the pieces; nothing touches GL yet.
    Impl(Platform& p, std::unique_ptr<Simulation> s, ViewerConfig c)
        : platform(p), sim(std::move(s)), config(std::move(c)) {}

    /// The OBJ files of the assets' meshes folder for the Scene panel, the running one chosen, of
    /// its colliders folder for the Contacts panel, and the scene files of its scenes folder for
    /// the Files panel.
    void list_meshes();
    /// ImGui frame start, input to camera / queued work, the panels.
    void begin_ui(const InputState& in);
    /// fps, owed real-time frames, simulated frames per second.
    void update_rates(double now, double dt);
    /// With the solver idle: finished batch in, queued work applied, next batch out, vertices up.
    void advance(const InputState& in, double now);
    /// The scene and the panels; read back into `capture` when given.
    void draw(const InputState& in, Image* capture);
    /// Camera moves now; grab / drag / release are queued (WantCaptureMouse respected).
    void handle_pointer(const InputState& in, bool imgui_mouse);
    /// Shortcut keys to actions (not while ImGui wants the keyboard; Esc and Enter always).
    void handle_keys(const InputState& in, bool imgui_keyboard);
    /// Esc: closes an open list or dialog, lets go of a field or slider; from the plain view it
    /// quits, asking first while the timeline keeps frames not exported.
    void escape();
    /// Applies queued grab / drag / release (solver idle); `in` is this frame's input.
    void apply_pointer(const InputState& in);
    /// Applies queued actions in order (solver idle).
    void apply_actions();
    /// Applies one action (by kind, one of the apply_ functions below).
    void apply(const Action& a);
    /// Pause, step, reset, framing, the timeline's seek and play, quit.
    void apply_control(const Action& a);
    /// Mode, hybrid threshold, backend, parameters.
    void apply_solver(const Action& a);
    /// Add collider (under the cloth's centre), move collider (carried while running, placed
    /// while paused): viewer_colliders.cpp.
    void apply_collider(const Action& a);
    /// Attaches the particle under the ray to the chosen collider (Alt+click), where it is.
    void attach_picked(const Ray& ray);
    /// Attaches every particle touching collider `index` now to it, where it is.
    void attach_touching(int index);
    /// The collider the Contacts tab shows: the one chosen, else the newest (-1: none).
    int chosen_collider() const;
    /// A new cloth from the Scene panel; the grid fields follow a preset's grid.
    void apply_rebuild(const Action& a);
    /// New parameters for the running cloth; mesh colliders without their mesh (new, rescaled) are
    /// read first. On failure nothing changes.
    Status set_params(const SimParams& params);
    /// Open / save a scene file, export the timeline; the Files panel shows the outcome.
    void apply_file(const Action& a);
    /// Back to the start: the simulation, the timeline and the camera; the pins stay as they are.
    void reset();
    /// Replaces the cloth by the scene's; old one kept on failure. `keep_setup`: the running
    /// params, mode and backend stay (the Scene panel); else the scene's own (an opened file).
    Status rebuild(const SceneDesc& scene, bool keep_setup = true);
    /// The running scene: the cloth as built, the running params, mode and backend.
    SceneDesc running_scene() const;
    /// Writes the timeline's kept frames through a FrameExporter (Export OBJ / USD).
    Status export_timeline(const ExportSpec& spec);
    /// Vertices to the GL buffer (interop or host), stretch error now and then.
    void upload_vertices(double now);
    /// Folds a finished batch into the stats.
    void take_batch();
    /// Starts the next batch if any frame is owed (or a single step asked for).
    void start_batch();
    /// A new cloth: renderer topology, counts, the timeline restarted, pins, the camera framed.
    void on_new_cloth();
    /// The cloth tore (or a torn one was reset): the renderer re-reads the triangles, the
    /// counts are taken again and the timeline restarts (its frames have the old particles).
    void follow_topology();
    /// Window title: cloth, mode, backend and why.
    void update_title();
    /// Frames the cloth as it is now and the colliders (the sphere, the ground under the
    /// cloth) in the part of the window the panels leave free; from the start orientation
    /// when `start_view`, else from the current one.
    void frame_camera(bool start_view);
    /// Pin markers from the simulation's pinned particles; ui.scene's pins follow them.
    void refresh_pins();
    /// Shows recorded frame `frame` (paused); play or a step continues from it.
    void seek(long long frame);
    /// Restores recorded frame `frame` into the simulation (false when it is not kept).
    bool show_frame(long long frame);
    /// Pause / resume (stops a playback); resuming from an earlier frame notes what it drops.
    void toggle_pause();
    /// Starts playing the kept frames back (from the first when the newest is shown), or stops.
    void toggle_playback();
    /// While playing back: the next kept frames that wall time owes (lockstep: one a frame).
    void play_back();
    /// The timeline's numbers in stats.
    void update_replay_stats();
    /// stats.backend from the solver (machine names hidden when reproducible).
    void refresh_backend();
};

}  // namespace drape
