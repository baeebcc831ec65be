// `drape view` (and plain `drape`): the GLFW window around ViewerApp.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/scene_options.h"
#include "drape/scene.h"
#include "platform/glfw_platform.h"
#include "render/viewer_app.h"

namespace drape {

namespace {

/// Without CUDA the default cloth keeps the seed's 5 m size at a resolution two CPU cores
/// simulate in real time (docs/BENCHMARKS.md, "Viewer").
constexpr int kCpuGrid = 100;
constexpr int kCudaGrid = 500;  // the seed's scene
constexpr float kSeedClothSize = 5.0f;

/// Options of `view` beyond the shared scene options.
struct ViewOptions {
    std::string screenshot;  // PNG of the last frame (with --frames)
    int width = 1280;
    int height = 720;
    bool realtime = false;   // with --frames: pace like the window does, not lockstep
    bool wireframe = false;
    bool pass_view = false;
    bool paused = false;
};

const char* kHeadlessHint = "use the headless commands instead: drape run, drape shot";

/// OpenMP threads when --threads is not given: 0, the solver's automatic count, which drops
/// threads while measured frames say fewer are faster (a render thread or another process
/// taking a core stalls OpenMP's barriers: 835 ms/frame with 2 fixed threads against 43 with
/// 1 on 2 cores, docs/BENCHMARKS.md, "Viewer").
int default_viewer_threads() { return 0; }

int run_view(SceneOptions opts, const ViewOptions& vo) {
    // The default cloth depends on where it will run.
    std::string why;
    const bool default_scene = opts.grid.empty() && opts.mesh.empty();
    const std::string planned = opts.backend == "auto" ? auto_backend(&why) : opts.backend;
    const bool cuda = planned == "cuda";
    Result<SceneSetup> setup = build_scene(opts, cuda ? kCudaGrid : kCpuGrid);
    if (!setup) {
        std::cerr << "drape view: " << setup.error() << "\n";
        return 2;
    }
    for (const std::string& w : setup.value().warnings) std::cerr << "drape view: warning: " << w << "\n";
    SceneDesc desc;
    desc.pins = opts.pins == "corners" ? Pins::TopCorners : Pins::None;
    if (!opts.mesh.empty()) {
        desc.use_mesh = true;
        desc.mesh_path = opts.mesh;
    }
    // The grid the Scene panel starts from: the one given, else this machine's default.
    desc.grid.nx = desc.grid.ny = cuda ? kCudaGrid : kCpuGrid;
    desc.grid.spacing = kSeedClothSize / static_cast<float>(desc.grid.nx);
    const bool spacing_given = opts.spacing != SceneOptions{}.spacing;
    if (!opts.grid.empty()) {
        desc.grid = parse_grid(opts.grid, kCpuGrid).value();  // build_scene accepted it
        desc.grid.spacing = static_cast<float>(opts.spacing);
    } else if (opts.mesh.empty()) {
        if (spacing_given) desc.grid.spacing = static_cast<float>(opts.spacing);
        if (default_scene && !cuda) {
            Result<ClothModel> m = build_grid(desc.grid);
            if (!m) {
                std::cerr << "drape view: " << m.error() << "\n";
                return 2;
            }
            setup.value().model = m.take();
            apply_pins(setup.value().model, desc.pins);
        }
    }
    std::string note;
    auto sim = make_simulation(setup.value(), opts, &note);
    if (!sim) {
        std::cerr << "drape view: " << sim.error() << "\n";
        return 2;
    }
    if (note.empty() && default_scene && !cuda) note = "CPU-sized default scene";
    else if (default_scene && !cuda) note += "; CPU-sized default scene";

    const bool bounded = opts.frames > 0;
    auto platform = GlfwPlatform::create(vo.width, vo.height, "drape", !bounded);
    if (!platform) {
        std::cerr << "drape view: " << platform.error() << "; " << kHeadlessHint << "\n";
        return 2;
    }
    ViewerConfig cfg;
    cfg.lockstep = bounded && !vo.realtime;
    cfg.scene = desc;
    cfg.solver_options.threads = opts.threads;
    cfg.backend_note = note;
    ViewerApp app(*platform.value(), sim.take(), cfg);
    Status s = app.init();
    if (!s.ok()) {
        std::cerr << "drape view: " << s.error << "; " << kHeadlessHint << "\n";
        return 2;
    }
    app.ui().view.wireframe = vo.wireframe;
    app.ui().view.pass_view = vo.pass_view;
    app.ui().paused = vo.paused;

    int rendered = 0;
    const double t0 = platform.value()->time();
    for (;;) {
        const bool last = bounded && rendered + 1 == opts.frames;
        if (!app.frame(last ? vo.screenshot : std::string())) break;
        ++rendered;
        if (last) break;
    }
    const double secs = platform.value()->time() - t0;
    const Simulation& done = app.simulation();
    const Stats& st = app.stats();
    if (bounded) {
        std::printf("drape view: %d frames rendered in %.2f s (%.1f fps), %lld simulated, sim %.2f ms/frame, "
                    "%s %s, %s, %s\n",
                    rendered, secs, secs > 0 ? rendered / secs : 0.0, done.frame(), st.sim_ms,
                    done.model().name.c_str(), to_string(done.mode()), st.backend.name.c_str(),
                    st.vertex_path.c_str());
    }
    if (!app.error().empty()) {
        std::cerr << "drape view: " << app.error() << "\n";
        return app.screenshot_error().empty() ? 1 : 2;  // a bad output path is bad input
    }
    return 0;
}

}  // namespace

void register_view_command(CLI::App& root, int& exit_code) {
    auto opts = std::make_shared<SceneOptions>();
    auto vo = std::make_shared<ViewOptions>();
    CLI::App* cmd = root.add_subcommand("view", "open the viewer window (the default command)");
    add_scene_options(cmd, *opts);
    cmd->add_option("--screenshot", vo->screenshot, "with --frames: save the last frame (with the UI) as PNG");
    cmd->add_option("--width", vo->width, "window width")->check(CLI::Range(64, 8192))->capture_default_str();
    cmd->add_option("--height", vo->height, "window height")->check(CLI::Range(64, 8192))->capture_default_str();
    cmd->add_flag("--realtime", vo->realtime, "with --frames: pace in real time (default: one sim frame per frame)");
    cmd->add_flag("--wireframe", vo->wireframe, "start in wireframe");
    cmd->add_flag("--pass-view", vo->pass_view, "start painting constraints by solver pass");
    cmd->add_flag("--paused", vo->paused, "start paused");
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
