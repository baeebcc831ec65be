// One still frame of a Simulation through the viewer's own frame loop (ViewerApp, lockstep and
// paused) on any platform: what `drape shot` writes.
#pragma once

#include <functional>
#include <memory>

#include "drape/simulation.h"
#include "platform/platform.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/strain_view.h"
#include "viewer/viewer_app.h"

namespace drape {

/// What the still shows besides the scene.
struct StillView {
    bool ui = false;           ///< draw the ImGui panels
    bool wireframe = false;    ///< cloth as wireframe
    bool pass_colors = false;  ///< cloth painted by solver pass
    bool strain = false;       ///< cloth painted by strain (the strain view)
    float strain_range = kDefaultStrainRange;  ///< the strain view's range (fraction)
    /// Called with the camera framed as the viewer frames a scene at its start (the cloth, the
    /// sphere, the colliders and the ground under them) to change it; none: that view.
    std::function<void(Camera&)> adjust_camera;
};

/// Number of frames rendered (without stepping) before the one read back: ImGui hides
/// windows that fit their contents on the frame they appear and settles their size on the
/// next, so the third frame is the first with the final layout.
constexpr int kSettleFrames = 3;

/// Renders a simulation's frames one after another through one ViewerApp (lockstep, paused
/// between steps): an image sequence or a video keeps one camera, framed at the start.
class StillSequence {
public:
    /// Starts the viewer on the simulation as it is. Fails with one line when the renderer
    /// cannot start.
    static Result<std::unique_ptr<StillSequence>> create(std::unique_ptr<Simulation> sim, Platform& platform,
                                                         const StillView& view, const ViewerConfig& config);
    /// Simulates `frames` frames (the timeline and the stats follow).
    Status step(int frames) { return app_->simulate(frames); }
    /// The current state, drawn and read back.
    Result<Image> render();
    /// The simulation.
    Simulation& simulation() { return app_->simulation(); }

private:
    explicit StillSequence(std::unique_ptr<ViewerApp> app) : app_(std::move(app)) {}
    std::unique_ptr<ViewerApp> app_;
    bool settled_ = false;  ///< the first render has drawn kSettleFrames
};

/// Renders the simulation's current state (paused: nothing is stepped) and reads the last
/// frame back. The platform's pointer should hover nothing. Fails with one line when the
/// renderer cannot start.
Result<Image> render_still(std::unique_ptr<Simulation> sim, Platform& platform, const StillView& view,
                           const ViewerConfig& config);

/// render_still of a simulation the caller keeps: `sim` is lent to the viewer for the still
/// and handed back, the same object (its state, views into its arrays and pins unchanged), on
/// failure too.
Result<Image> render_still_lent(std::unique_ptr<Simulation>& sim, Platform& platform, const StillView& view,
                                const ViewerConfig& config);

}  // namespace drape
