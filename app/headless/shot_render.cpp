#include "shot.h"

namespace drape {

Result<Image> render_shot(std::unique_ptr<Simulation> sim, OsmesaPlatform& platform,
                          const ShotView& view, const ViewerConfig& config) {
    ViewerConfig cfg = config;
    cfg.lockstep = true;      // no worker thread, no wall-clock pacing
    cfg.reproducible = true;  // no CPU name or solver wall times in the panels
    ViewerApp app(platform, std::move(sim), cfg);
    Status started = app.init();
    if (!started.ok()) return Result<Image>::failure(started.error);
    UiState& ui = app.ui();
    ui.paused = true;  // the caller stepped the simulation; rendering must not move it
    ui.show_panels = view.ui;
    ui.view.wireframe = view.wireframe;
    ui.view.pass_view = view.pass_colors;
    for (int i = 0; i < kSettleFrames; ++i) {
        platform.set_mouse(-1.0f, -1.0f, false);  // off-screen: hovers nothing
        if (!app.frame()) return Result<Image>::failure("the off-screen frame loop stopped");
        if (!app.error().empty()) return Result<Image>::failure(app.error());
    }
    return platform.read_pixels();
}

}  // namespace drape
