#include "viewer/still.h"

namespace drape {

namespace {

// A viewer for stills: lockstep, reproducible (the caller steps).
ViewerConfig still_config(const ViewerConfig& config, const StillView& view) {
    ViewerConfig cfg = config;
    cfg.lockstep = true;      // no worker thread, no wall-clock pacing
    cfg.reproducible = true;  // no CPU name or solver wall times in the panels
    cfg.show_ui = view.ui;
    return cfg;
}

// Starts the viewer and sets the view: paused, as rendering must not move the simulation.
Status start(ViewerApp& app, const StillView& view) {
    Status started = app.init();
    if (!started.ok()) return started;
    UiState& ui = app.ui();
    ui.paused = true;  // the caller steps the simulation; rendering must not move it
    ui.view.wireframe = view.wireframe;
    ui.view.pass_view = view.pass_colors;
    ui.view.strain_view = view.strain;
    ui.view.strain_range = view.strain_range;
    if (view.adjust_camera) view.adjust_camera(ui.view.camera);
    return Status::success();
}

Result<std::unique_ptr<ViewerApp>> start_viewer(std::unique_ptr<Simulation> sim, Platform& platform,
                                                const StillView& view, const ViewerConfig& config) {
    auto app = std::make_unique<ViewerApp>(platform, std::move(sim), still_config(config, view));
    Status started = start(*app, view);
    if (!started.ok()) return Result<std::unique_ptr<ViewerApp>>::failure(started.error);
    return app;
}

// Draws `frames` frames and reads back the last.
Result<Image> draw_frames(ViewerApp& app, int frames) {
    Image image;
    for (int i = 0; i < frames; ++i) {
        const bool last = i + 1 == frames;
        if (!app.frame(last ? &image : nullptr)) return Result<Image>::failure("the off-screen frame loop stopped");
        if (!app.error().empty()) return Result<Image>::failure(app.error());
    }
    return image;
}

}  // namespace

Result<Image> render_still(std::unique_ptr<Simulation> sim, Platform& platform, const StillView& view,
                           const ViewerConfig& config) {
    auto app = start_viewer(std::move(sim), platform, view, config);
    if (!app) return Result<Image>::failure(app.error());
    return draw_frames(*app.value(), kSettleFrames);
}

Result<Image> render_still_lent(std::unique_ptr<Simulation>& sim, Platform& platform, const StillView& view,
                                const ViewerConfig& config) {
    ViewerApp app(platform, std::move(sim), still_config(config, view));
    Status started = start(app, view);
    Result<Image> image = started.ok() ? draw_frames(app, kSettleFrames) : Result<Image>::failure(started.error);
    sim = app.take_simulation();
    return image;
}

Result<std::unique_ptr<StillSequence>> StillSequence::create(std::unique_ptr<Simulation> sim, Platform& platform,
                                                             const StillView& view, const ViewerConfig& config) {
    auto app = start_viewer(std::move(sim), platform, view, config);
    if (!app) return Result<std::unique_ptr<StillSequence>>::failure(app.error());
    return std::unique_ptr<StillSequence>(new StillSequence(app.take()));
}

Result<Image> StillSequence::render() {
    // Panels resize to fit their numbers one frame late: two frames per image settle them.
    const int frames = settled_ ? 2 : kSettleFrames;
    settled_ = true;
    return draw_frames(*app_, frames);
}

}  // namespace drape
