// The ImGui panels (Solver, Scene, Stats, the replay timeline) and the pass view's legend. They
// read the simulation and return what the user asked for as Actions; ViewerApp applies them
// between solver steps. Keeping every UI decision here means a click in the off-screen tests
// changes the Simulation exactly as in the window.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "drape/metrics.h"
#include "drape/scene.h"
#include "drape/simulation.h"
#include "render/renderer.h"

namespace drape {

/// One request from the panels or the keyboard.
struct Action {
    /// What to do.
    enum class Kind {
        TogglePause,   ///< pause / resume
        Step,          ///< one frame while paused
        Reset,         ///< back to the initial state
        SetMode,       ///< `mode`
        SetBackend,    ///< `backend` (state kept)
        SetParams,     ///< `params`
        SetHybrid,     ///< `fraction`
        Rebuild,       ///< new cloth from `scene` (params, mode and backend kept)
        Frame,         ///< camera frames the cloth and the colliders as they are now
        Seek,          ///< pause and show recorded `frame` (play continues from it)
        TogglePlayback,  ///< play the kept frames back (no simulation) from the one shown, or stop
        AddCollider,   ///< append `collider`, moved from the origin to under the cloth's centre
                       ///< (a mesh is read from its mesh_file)
        MoveCollider,  ///< collider `index` to centre `point`: carried there while running, placed while paused
        AttachTouching,  ///< the particles touching collider `index` attached to it where they are
        OpenScene,     ///< a new simulation from the scene file `path` (its params, mode, backend)
        SaveScene,     ///< the running scene to the scene file `path`
        ExportObj,     ///< the timeline's frames to `path`/cloth_NNNN.obj
        ExportUsd,     ///< the timeline's frames to the USD stage `path`
        Quit,          ///< end the viewer (the quit dialog's button)
    };
    Kind kind = Kind::TogglePause;        ///< what
    SolveMode mode = SolveMode::Hybrid;   ///< for SetMode
    std::string backend;                  ///< for SetBackend
    SimParams params;                     ///< for SetParams
    float fraction = 0.0f;                ///< for SetHybrid
    SceneDesc scene;                      ///< for Rebuild
    long long frame = 0;                  ///< for Seek
    Collider collider;                    ///< for AddCollider
    int index = -1;                       ///< for MoveCollider
    Vec3 point;                           ///< for MoveCollider
    std::string path;                     ///< for OpenScene, SaveScene, ExportObj, ExportUsd
};

/// The collider moved by `d` (a capsule: both ends of its segment; any other: its centre).
Collider translated(const Collider& c, Vec3 d);

/// Length of the plotted histories (frames).
constexpr int kHistory = 240;

/// Measurements the panels show; ViewerApp fills them (only while the solver is idle).
struct Stats {
    double fps = 0.0;               ///< rendered frames per second (smoothed)
    double frame_ms = 0.0;          ///< wall time of one rendered frame (smoothed)
    double sim_ms = 0.0;            ///< solver time per simulated frame (smoothed)
    double sim_fps = 0.0;           ///< simulated frames per second of wall time
    bool slower_than_real_time = false;  ///< less than 1 s simulated per 1 s of wall time
    bool solver_limited = false;    ///< ... because the solver needs more than real time per frame
    bool lockstep = false;          ///< one simulated frame per rendered frame (no pacing)
    StageTimes stages;              ///< per-stage times of the last step (per frame)
    double upload_ms = 0.0;         ///< vertices to the GL buffer (host copy or interop), smoothed
    StretchError stretch;           ///< of the last measured state
    long long frame = 0;            ///< simulated frames since reset
    BackendInfo backend;            ///< running backend
    std::string backend_note;       ///< why this backend (e.g. "no CUDA device: omp")
    std::string vertex_path;        ///< "host upload" / "CUDA-GL interop" (+ why)
    std::string gl_version;         ///< GL_VERSION of the context
    int draw_stride = 1;            ///< >1: the cloth is drawn over every k-th grid vertex
    int type_counts[kNumConstraintTypes] = {0, 0, 0};  ///< constraints per type (set per cloth)
    std::string error;              ///< last failure (non-finite state, bad rebuild), shown in red
    /// No wall clock in the picture (shots, goldens): fps and solver times are not measured
    /// and the panels say "headless" instead of showing numbers.
    bool headless = false;
    Vec3 cloth_size;                ///< extent of the cloth as built (m)
    int replay_frames = 0;          ///< frames kept for the timeline
    long long replay_first = 0;     ///< oldest kept frame
    int replay_capacity = 0;        ///< most frames this cloth keeps
    double replay_mb = 0.0;         ///< memory they hold (MB)
    double record_ms = 0.0;         ///< recording one simulated frame for the replay (smoothed)
    std::string timeline_note;      ///< what the last continue from an earlier frame dropped
    std::vector<float> fps_history;      ///< last kHistory fps values
    std::vector<float> sim_ms_history;   ///< last kHistory sim ms values
    std::vector<float> stretch_history;  ///< last kHistory mean stretch errors
};

/// A scene the Scene panel offers with one click: an example scene file, or a grid over the
/// running parameters.
struct Preset {
    std::string name;   ///< the button's label (and its widget_rects name)
    std::string file;   ///< a scene file to open, or "" for `scene` over the running parameters
    SceneDesc scene;    ///< what it runs (read from `file` when there is one)
};

/// The presets: the lecture's 500x500 and the flag and table cloth of `scene_files` (where they
/// are among them), a CPU-sized drape (100x100 cells of 5 cm, the CPU's default scene) and a
/// small fast one (40x40 of 5 cm).
std::vector<Preset> make_presets(const std::vector<std::string>& scene_files);

/// About how long one frame of `scene` takes here (ms): its constraint solves per frame at the
/// rate the running cloth is measured at (Stats::sim_ms), or, unmeasured (headless), at
/// kCpuSolvesPerSecond / kCudaSolvesPerSecond for the running backend; self-collision counts
/// kSelfCollisionCostFactor times. 0 when the scene's size is not known without building it (a mesh).
double estimate_frame_ms(const SceneDesc& scene, const Simulation& running, const Stats& stats);

/// What the panels keep between frames (and what they edit that is not in the Simulation).
struct UiState {
    ViewState view;            ///< camera and display toggles (the panels flip them)
    bool paused = false;       ///< simulation paused
    bool show_panels = true;   ///< draw the panels at all
    SceneDesc scene;           ///< what runs now (set by every rebuild)
    GridSpec next_grid;        ///< the grid "Build grid" makes (edited in the Scene panel)
    std::vector<std::string> backends;  ///< backends selectable here (available_backends())
    std::vector<std::string> meshes;    ///< OBJ files found in the assets' meshes folder
    int mesh_choice = -1;      ///< index into meshes for the next load
    std::vector<std::string> collider_files;  ///< OBJ files found in the assets' colliders folder
    int collider_choice = 1;   ///< what "Add collider" adds: sphere, box, capsule, then collider_files
    float tab_heights[2] = {0.0f, 0.0f};  ///< the Contacts and Files tabs' rows, as tall as last drawn (px)
    int collider_chosen = -1;  ///< the collider whose size and turn the Contacts tab shows (-1: the newest)
    std::vector<std::string> scenes;    ///< scene files found in the assets' scenes folder
    int scene_choice = -1;     ///< index into scenes for the next open
    std::vector<Preset> presets;  ///< the Scene panel's presets (make_presets)
    int preset_asked = -1;     ///< a slow preset waiting for "Run it" in its dialog (-1: none)
    std::string scene_path = "drape_scene.json";  ///< where Save scene writes (the opened file's name after Open)
    std::string export_path = "drape_export";     ///< Export writes <path>/cloth_NNNN.obj or <path>.usda
    std::string file_status;   ///< what the last open, save or export did (or why it failed)
    float wind_heading = 0.0f; ///< the wind's heading (degrees about the vertical), kept while it is still
    bool show_help = false;    ///< the help overlay of keys and mouse (F1, ?)
    bool playing_back = false; ///< the timeline plays its kept frames back (the simulation paused)
    bool ask_quit = false;     ///< open the quit dialog (Esc with frames not exported); the panels clear it
    bool quit_dialog_open = false;  ///< the quit dialog is shown (set by the panels each frame)
};

/// The window columns the panels take (left: Solver and Scene, right: Stats) and the timeline
/// bar at the bottom, in pixels: the camera frames the scene in the rest.
struct PanelLayout {
    static constexpr float kMargin = 8.0f;        ///< gap to the window edge
    static constexpr float kLeftWidth = 330.0f;   ///< Solver and Scene panels
    static constexpr float kRightWidth = 340.0f;  ///< Stats panel, Contacts and Files tabs
    static constexpr float kBottomHeight = 62.0f; ///< timeline
};
/// The part of a w x h window the panels leave free (the whole window when they are hidden or
/// the window is too narrow for them to leave anything).
ViewRect free_area(int w, int h, bool panels_shown);

/// Draws the three panels for the current ImGui frame.
class Panels {
public:
    /// Draws Solver, Scene, Stats and the timeline (when ui.show_panels) and the pass legend
    /// (when the pass view is on); returns the user's requests in the order made.
    /// Display toggles (wireframe, pass view, ...) change `ui` directly.
    std::vector<Action> draw(const Simulation& sim, const Stats& stats, UiState& ui);
    /// Screen rectangles (x, y, w, h in window pixels) of the clickable widgets of the last
    /// draw(), by stable name, for click tests: "Jacobi", "Coloring", "Hybrid", "Seed split",
    /// "device", "backend", "Pause" (also while it reads Resume), "Step", "Reset", "wireframe",
    /// "ground", "paint by pass", "pass type", "Frame", "mouse help", "Help", "grid", "cell",
    /// "Build grid", "sphere", "radius", "pins none", "pins top corners", each preset by its name
    /// ("lecture 500x500", "CPU drape 100x100", "small fast", "flag", "table cloth"), "mesh",
    /// "Load mesh", "substeps", "Jacobi scale", "hybrid threshold", "stretch", "shear",
    /// "bending", "gravity", "air rows" (the air's header; under it "air", "gusts", "wind",
    /// "wind heading"), "strain", "strain bar",
    /// "strain range", "timeline", "play", "replay", "pass strip", "pass", "Contacts tab",
    /// "Files tab" and the chosen tab's: "self-collision", "collision radius", "friction",
    /// "thickness", "new collider", "Add collider", "choose N", "collider N" and "remove N" (N
    /// from 1), "collider size", "collider turn"; "scene file", "Open scene", "scene path",
    /// "Save scene", "export path", "Export OBJ", "Export USD"; in dialogs "Quit", "Keep
    /// running", "Run preset", "Cancel preset", "Close help". Only widgets of drawn windows and
    /// of the chosen tab appear.
    const std::map<std::string, std::array<float, 4>>& widget_rects() const { return rects_; }

private:
    std::map<std::string, std::array<float, 4>> rects_;  ///< filled by draw()
};

/// The timeline's status line: the kept frames, their memory and the recording cost; while a
/// frame before the newest is shown, that continuing from it drops the frames after it.
std::string timeline_text(const Stats& stats, const UiState& ui);

/// The key that switches to a mode ('j', 'c', 'h'; '\0' for none), shown on its button.
char mode_key(SolveMode m);

/// Records the last ImGui item's rectangle under `name` (used while the panels draw).
void note_rect(std::map<std::string, std::array<float, 4>>& rects, const std::string& name);

/// Appends a value to a history, keeping the last kHistory.
void push_history(std::vector<float>& history, float value);

}  // namespace drape
