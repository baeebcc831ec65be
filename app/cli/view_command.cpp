// `drape view` (and plain `drape`): the GLFW window around ViewerApp.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/int_option.h"
#include "cli/scene_options.h"
#include "cli/view_choice.h"
#include "drape/scene.h"
#include "platform/frame_memory.h"
#include "platform/glfw_platform.h"
#include "viewer/viewer_app.h"

namespace drape {

namespace {

/// Options of `view` beyond the shared scene options.
struct ViewOptions {
    std::string screenshot;  // PNG of the last frame (with --frames)
    int width = 1280;
    int height = 720;
    bool realtime = false;   // with --frames: pace like the window does, not lockstep
    bool wireframe = false;
    bool pass_view = false;
    ViewChoice choice;  // --view, --strain-range
    bool paused = false;
    bool no_ui = false;      // start with the panels hidden (Tab shows them)
};

const char* kHeadlessHint = "use the headless commands instead: drape run, drape shot";

/// OpenMP threads when --threads is not given: 0, the solver's automatic count, which drops
/// threads while measured frames say fewer are faster (a render thread or another process
/// taking a core stalls OpenMP's barriers: 835 ms/frame with 2 fixed threads against 43 with
/// 1 on 2 cores, docs/BENCHMARKS.md, "Viewer").
int default_viewer_threads() { return 0; }

int fail(const std::string& why, const char* hint = nullptr, int code = kExitBadInput) {
    std::cerr << "drape view: " << why << (hint ? std::string("; ") + hint : "") << "\n";
    return code;
}

/// Runs the window until closed, or for `frames` frames (> 0), the last one read into `last`.
int frame_loop(ViewerApp& app, int frames, Image* last) {
    int rendered = 0;
    for (;;) {
        const bool final_frame = frames > 0 && rendered + 1 == frames;
        if (!app.frame(final_frame ? last : nullptr)) break;
        ++rendered;
        if (final_frame) break;
    }
    return rendered;
}

void print_summary(ViewerApp& app, int rendered, double secs) {
    const Simulation& done = app.simulation();
    const Stats& st = app.stats();
    std::printf("drape view: %d frames rendered in %.2f s (%.1f fps), %lld simulated, sim %.2f ms/frame, "
                "replay recording %.3f ms/frame, %s %s, %s, %s\n",
                rendered, secs, secs > 0 ? rendered / secs : 0.0, done.frame(), st.sim_ms, st.record_ms,
                done.model().name.c_str(), to_string(done.mode()), st.backend.name.c_str(), st.vertex_path.c_str());
}

int run_view(const SceneOptions& opts, const ViewOptions& vo) {
    std::string default_note;
    Result<SceneDesc> scene = scene_from_options(opts, kBackendAwareGrid, &default_note);
    if (!scene) return fail(scene.error());
    if (!vo.screenshot.empty()) {
        Status writable = check_writable(vo.screenshot);
        if (writable.ok() && !image_format_for(vo.screenshot)) writable.error = image_format_for(vo.screenshot).error();
        if (!writable.ok()) return fail(writable.error);
    }
    const int per_pixel = kWindowFrameBytesPerPixel + (vo.screenshot.empty() ? 0 : kScreenshotBytesPerPixel);
    Status memory = check_frame_memory(vo.width, vo.height, per_pixel,
                                       "the " + std::to_string(vo.width) + "x" + std::to_string(vo.height) + " window");
    if (!memory.ok()) return fail(memory.error, nullptr, kExitOutOfMemory);
    std::vector<std::string> warnings;
    Result<ClothModel> cloth = build_cloth(scene.value(), &warnings);
    if (!cloth) return fail(cloth.error());
    Status colliders = load_colliders(scene.value(), &warnings);
    if (!colliders.ok()) return fail(colliders.error);
    for (const std::string& w : warnings) std::cerr << "drape view: warning: " << w << "\n";
    std::string note;
    auto sim = create_simulation(scene.value(), cloth.take(), &note);
    if (!sim) return fail(sim.error());
    if (!default_note.empty()) note += (note.empty() ? "" : "; ") + default_note;

    const bool bounded = opts.frames > 0;
    auto platform = GlfwPlatform::create(vo.width, vo.height, "drape", !bounded);
    if (!platform) return fail(platform.error(), kHeadlessHint);
    ViewerConfig cfg;
    cfg.lockstep = bounded && !vo.realtime;
    cfg.scene = scene.value();
    cfg.backend_note = note;
    cfg.show_ui = !vo.no_ui;
    ViewerApp app(*platform.value(), sim.take(), cfg);
    Status s = app.init();
    if (!s.ok()) return fail(s.error, kHeadlessHint);
    ViewToggles t{vo.wireframe, vo.pass_view, false, kDefaultStrainRange};
    apply_view_choice(vo.choice, t);
    app.ui().view.wireframe = t.wireframe;
    app.ui().view.pass_view = t.pass_view;
    app.ui().view.strain_view = t.strain;
    app.ui().view.strain_range = t.strain_range;
    app.ui().paused = vo.paused;

    Image last;
    const double t0 = platform.value()->time();
    const int rendered = frame_loop(app, opts.frames, vo.screenshot.empty() ? nullptr : &last);
    if (bounded) print_summary(app, rendered, platform.value()->time() - t0);
    if (!vo.screenshot.empty()) {
        Status wrote = write_image_atomic(vo.screenshot, last);
        if (!wrote.ok()) return fail(wrote.error);  // a bad output path is bad input
    }
    if (!app.error().empty()) {
        std::cerr << "drape view: " << app.error() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace

void register_view_command(CLI::App& root, int& exit_code) {
    auto opts = std::make_shared<SceneOptions>();
    auto vo = std::make_shared<ViewOptions>();
    CLI::App* cmd = root.add_subcommand("view", "open the viewer window (the default command)");
    add_scene_options(cmd, *opts);
    cmd->add_option("--screenshot", vo->screenshot, "with --frames: save the last frame as PNG");
    add_int_option(cmd, "--width", vo->width, "window width")->check(CLI::Range(64, 8192));
    add_int_option(cmd, "--height", vo->height, "window height")->check(CLI::Range(64, 8192));
    cmd->add_flag("--realtime", vo->realtime, "with --frames: pace in real time (default: one sim frame per frame)");
    cmd->add_flag("--wireframe", vo->wireframe, "start in wireframe");
    cmd->add_flag("--pass-view", vo->pass_view, "start painting constraints by solver pass");
    add_view_choice(cmd, vo->choice);
    cmd->add_flag("--paused", vo->paused, "start paused");
    cmd->add_flag("--no-ui", vo->no_ui, "start with the panels hidden (Tab shows them), e.g. for --screenshot");
    cmd->callback([cmd, opts, vo, &exit_code]() {
        if (!vo->screenshot.empty() && opts->frames <= 0) {
            std::cerr << "drape view: --screenshot needs --frames N (N >= 1)\n";
            exit_code = 2;
            return;
        }
        if (cmd->get_option("--threads")->count() == 0) opts->threads = default_viewer_threads();
        exit_code = run_view(*opts, *vo);
    });
}

int run_default_command(int& exit_code) {
    SceneOptions opts;
    opts.threads = default_viewer_threads();
    exit_code = run_view(opts, ViewOptions());
    return exit_code;
}

}  // namespace drape
