// `drape shot`: simulate N frames headless, render the last one through OSMesa, write a PNG.
// Every check that can fail runs before the simulation does, so bad input costs nothing and
// leaves nothing behind; the PNG itself is written to a temp file and renamed.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/scene_options.h"
#include "shot.h"

namespace drape {

namespace {

// Small enough that a software renderer and one CPU core draw it in well under a second.
constexpr int kDefaultShotGrid = 40;

struct ShotOptions {
    SceneOptions scene;
    std::string out;
    std::string size = "320x240";
    ShotView view;
    bool quiet = false;
};

int fail(const std::string& message) {
    std::fprintf(stderr, "drape shot: %s\n", message.c_str());
    return 2;
}

// How the cloth was built, for the Scene panel (which rebuilds from it).
SceneDesc scene_desc(const SceneOptions& s) {
    SceneDesc d;
    d.use_mesh = !s.mesh.empty();
    d.mesh_path = s.mesh;
    auto grid = parse_grid(s.grid, kDefaultShotGrid);
    if (grid) d.grid = grid.value();
    d.grid.spacing = static_cast<float>(s.spacing);
    d.pins = s.pins == "corners" ? Pins::TopCorners : Pins::None;
    d.mesh.pins = d.pins;
    return d;
}

int run_shot(const ShotOptions& o) {
    auto size = parse_size(o.size);
    if (!size) return fail(size.error());
    if (o.scene.frames < 0) return fail("--frames must be >= 0");
    Status writable = check_writable(o.out);
    if (!writable.ok()) return fail(writable.error);

    auto setup = build_scene(o.scene, kDefaultShotGrid);
    if (!setup) return fail(setup.error());
    // The context before the simulation: a machine without OSMesa fails in milliseconds.
    auto platform = OsmesaPlatform::create(size.value().first, size.value().second);
    if (!platform) return fail(platform.error());
    std::string note = setup.value().backend_note;
    auto sim = make_simulation(setup.value(), o.scene, &note);
    if (!sim) return fail(sim.error());

    const std::string backend = sim.value()->solver().info().name;
    const std::string mode = to_string(sim.value()->mode());
    Status stepped = sim.value()->step(o.scene.frames);
    if (!stepped.ok()) {
        std::fprintf(stderr, "drape shot: %s\n", stepped.error.c_str());
        return 1;
    }
    ViewerConfig config;
    config.scene = scene_desc(o.scene);
    config.backend_note = note;
    config.solver_options.threads = o.scene.threads;
    auto image = render_shot(sim.take(), *platform.value(), o.view, config);
    if (!image) return fail(image.error());
    Status wrote = write_png_atomic(o.out, image.value());
    if (!wrote.ok()) return fail(wrote.error);
    if (!o.quiet)
        std::printf("wrote %s (%dx%d, frame %d, %s %s, %s)%s%s\n", o.out.c_str(),
                    image.value().width, image.value().height, o.scene.frames, backend.c_str(),
                    mode.c_str(), platform.value()->description().c_str(),
                    note.empty() ? "" : "; ", note.c_str());
    return 0;
}

}  // namespace

void register_shot_command(CLI::App& root, int& exit_code) {
    auto opts = std::make_shared<ShotOptions>();
    opts->scene.frames = 60;
    CLI::App* cmd = root.add_subcommand(
        "shot", "Simulate N frames and render the last one off-screen (OSMesa, no display) to PNG");
    add_scene_options(cmd, opts->scene);
    cmd->add_option("--out", opts->out, "PNG file to write (written to a temp file, then renamed)")
        ->required();
    cmd->add_option("--size", opts->size, "image size WxH")->capture_default_str();
    cmd->add_flag("--ui", opts->view.ui, "draw the ImGui panels");
    cmd->add_flag("--wireframe", opts->view.wireframe, "draw the cloth as wireframe");
    cmd->add_flag("--pass-view", opts->view.pass_colors, "paint the cloth by solver pass");
    cmd->add_flag("-q,--quiet", opts->quiet, "print nothing on success");
    cmd->callback([opts, &exit_code]() { exit_code = run_shot(*opts); });
}

}  // namespace drape
