// The viewer's frame loop, shared by the window (`drape view`) and the off-screen screenshot
// path (`drape shot`): input -> camera / grab / shortcuts -> panels -> actions -> solver ->
// draw. It owns the Simulation, the Renderer and the ImGui context; a Platform gives it the
// GL context and input.
//
// Real-time mode (the window): the solver runs on a worker thread, so a solver slower than
// real time never freezes the UI; a batch simulates at most what wall time owes, stopping after
// the frame that ends past 25 ms of work (kBatchBudgetMs) or, when drawing is slower, past most
// of a drawn frame; a solver that needs more than a frame's time per frame makes the Stats panel
// say "slower than real time".
// Lockstep mode (tests, --frames): exactly one simulated frame per rendered frame, on the
// calling thread, so screenshots are reproducible.
#pragma once

#include <memory>
#include <string>

#include "drape/scene.h"
#include "drape/simulation.h"
#include "platform/platform.h"
#include "render/image.h"
#include "viewer/panels.h"

namespace drape {

/// How the viewer runs.
struct ViewerConfig {
    bool lockstep = false;        ///< one simulated frame per rendered frame, no worker thread
    /// How the initial cloth was built (the Scene panel rebuilds from it; solve.options are
    /// used for backend switches).
    SceneDesc scene;
    std::string backend_note;     ///< why this backend was chosen (shown in title and panel)
    bool show_ui = true;          ///< start with the panels shown (Tab toggles them)
    /// Shots and UI goldens: no machine-specific text (CPU / GPU name, threads, GL version) and
    /// no wall-clock numbers: the panels say "headless" and show the simulated time instead.
    bool reproducible = false;
};

/// The viewer: one instance per window / off-screen buffer.
class ViewerApp {
public:
    /// Takes the simulation; nothing touches GL until init().
    ViewerApp(Platform& platform, std::unique_ptr<Simulation> sim, ViewerConfig config);
    /// Joins the worker, frees GL objects and the ImGui context.
    ~ViewerApp();
    /// Not copyable (owns GL / thread / solver state).
    ViewerApp(const ViewerApp&) = delete;
    /// Not copyable.
    ViewerApp& operator=(const ViewerApp&) = delete;

    /// Creates the ImGui context, the platform's ImGui side and the renderer. On failure
    /// (e.g. no GL 3.3) the message says why; nothing is left half-initialised.
    Status init();
    /// One rendered frame. With `capture`, the frame (UI included) is also read back into it
    /// before it is presented. Returns false when the window was closed or Esc pressed.
    bool frame(Image* capture = nullptr);
    /// Lockstep only: simulates `frames` frames now, recorded on the timeline and counted in the
    /// stats as the Step button's are (for image sequences, whose view stays as it is). Fails
    /// with the simulation's error (a non-finite state).
    Status simulate(int frames);
    /// Waits for the worker thread, then returns the simulation (for final reports).
    Simulation& simulation();
    /// Waits for the worker thread and hands the simulation back (the Python module lends its
    /// own to a still): nothing but the destructor may be called afterwards.
    std::unique_ptr<Simulation> take_simulation();
    /// The panels' state (camera, toggles, pause): tests and commands may set it.
    UiState& ui();
    /// The panels (for widget_rects() in click tests).
    const Panels& panels() const;
    /// The measurements shown in the Stats panel.
    const Stats& stats() const;
    /// First hard failure (a non-finite state). Empty when none.
    const std::string& error() const;

private:
    /// State and GL / CUDA objects, defined in the .cpp.
    struct Impl;
    std::unique_ptr<Impl> impl_;  ///< the state
};

}  // namespace drape
