#include "viewer/still.h"

namespace drape {

Result<Image> render_still(std::unique_ptr<Simulation> sim, Platform& platform, const StillView& view,
                           const ViewerConfig& config) {
    ViewerConfig cfg = config;
    cfg.lockstep = true;      // no worker thread, no wall-clock pacing
    cfg.reproducible = true;  // no CPU name or solver wall times in the panels
    cfg.show_ui = view.ui;
    ViewerApp app(platform, std::move(sim), cfg);
    Status started = app.init();
    if (!started.ok()) return Result<Image>::failure(started.error);
    UiState& ui = app.ui();
    ui.paused = true;  // the caller stepped the simulation; rendering must not move it
    ui.view.wireframe = view.wireframe;
    ui.view.pass_view = view.pass_colors;
    Image image;
    for (int i = 0; i < kSettleFrames; ++i) {
        const bool last = i + 1 == kSettleFrames;
        if (!app.frame(last ? &image : nullptr)) return Result<Image>::failure("the off-screen frame loop stopped");
        if (!app.error().empty()) return Result<Image>::failure(app.error());
    }
    return image;
}

}  // namespace drape
