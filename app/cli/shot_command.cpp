// `drape shot`: simulate N frames headless, render the last one through OSMesa, write a PNG.
// Every check that can fail runs before the simulation does, so bad input costs nothing and
// leaves nothing behind; the PNG itself is written to a temp file and renamed.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/int_option.h"
#include "cli/scene_options.h"
#include "drape/printable.h"
#include "platform/frame_memory.h"
#include "platform/osmesa_platform.h"
#include "viewer/still.h"

namespace drape {

namespace {

// Small enough that a software renderer and one CPU core draw it in well under a second.
constexpr int kDefaultShotGrid = 40;

// Without --size: small enough for a scene shot to take well under a second; with --ui, the
// window's default size, which the panels are laid out for.
constexpr const char* kDefaultShotSize = "320x240";
constexpr const char* kDefaultUiShotSize = "1280x720";

struct ShotOptions {
    SceneOptions scene;
    std::string out;
    std::string size;  // "" = the default for the view
    StillView view;
    bool quiet = false;
};

int fail(const std::string& message, int code = kExitBadInput) {
    std::fprintf(stderr, "drape shot: %s\n", message.c_str());
    return code;
}

Result<std::pair<int, int>> parse_size(const std::string& text) {
    using R = Result<std::pair<int, int>>;
    const std::string why = "--size must be WxH with each side 1.." + std::to_string(kMaxOffscreenSize) +
                            " (got " + drape::quoted(text) + ")";
    const size_t x = text.find_first_of("xX");
    if (x == std::string::npos) return R::failure(why);
    long long w = 0, h = 0;
    if (!parse_decimal(text.substr(0, x), 1, kMaxOffscreenSize, w).empty() ||
        !parse_decimal(text.substr(x + 1), 1, kMaxOffscreenSize, h).empty())
        return R::failure(why);
    return std::make_pair(static_cast<int>(w), static_cast<int>(h));
}

int run_shot(const ShotOptions& o) {
    const std::string size_text = !o.size.empty() ? o.size : o.view.ui ? kDefaultUiShotSize : kDefaultShotSize;
    auto size = parse_size(size_text);
    if (!size) return fail(size.error());
    Status writable = check_writable(o.out);
    if (!writable.ok()) return fail(writable.error);
    const auto [width, height] = size.value();
    Status memory = check_frame_memory(width, height, kOffscreenFrameBytesPerPixel + kScreenshotBytesPerPixel,
                                       "--size " + size_text);
    if (!memory.ok()) return fail(memory.error, kExitOutOfMemory);
    Result<SceneDesc> scene = scene_from_options(o.scene, kDefaultShotGrid);
    if (!scene) return fail(scene.error());
    Result<ClothModel> cloth = build_cloth(scene.value());
    if (!cloth) return fail(cloth.error());
    // The context before the simulation: a machine without OSMesa fails in milliseconds.
    auto platform = OsmesaPlatform::create(width, height);
    if (!platform) return fail(platform.error());
    std::string note;
    auto sim = create_simulation(scene.value(), cloth.take(), &note);
    if (!sim) return fail(sim.error());

    const std::string backend = sim.value()->solver().info().name;
    const std::string mode = to_string(sim.value()->mode());
    Status stepped = sim.value()->step(o.scene.frames);
    if (!stepped.ok()) {
        std::fprintf(stderr, "drape shot: %s\n", stepped.error.c_str());
        return 1;
    }
    ViewerConfig config;
    config.scene = scene.value();
    config.backend_note = note;
    auto image = render_still(sim.take(), *platform.value(), o.view, config);
    if (!image) return fail(image.error());
    Status wrote = write_png_atomic(o.out, image.value());
    if (!wrote.ok()) return fail(wrote.error);
    if (!o.quiet)
        std::printf("wrote %s (%dx%d, frame %d, %s %s, %s)%s%s\n", o.out.c_str(), image.value().width,
                    image.value().height, o.scene.frames, backend.c_str(), mode.c_str(),
                    platform.value()->description().c_str(), note.empty() ? "" : "; ", note.c_str());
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
    cmd->add_option("--size", opts->size,
                    std::string("image size WxH (default ") + kDefaultShotSize + ", with --ui " + kDefaultUiShotSize + ")")
        ->check(CLI::Validator([](std::string& v) { return v.empty() ? std::string("must not be empty") : ""; },
                               "WxH"));
    cmd->add_flag("--ui", opts->view.ui, "draw the ImGui panels");
    cmd->add_flag("--wireframe", opts->view.wireframe, "draw the cloth as wireframe");
    cmd->add_flag("--pass-view", opts->view.pass_colors, "paint the cloth by solver pass");
    cmd->add_flag("-q,--quiet", opts->quiet, "print nothing on success");
    cmd->callback([opts, &exit_code]() { exit_code = run_shot(*opts); });
}

}  // namespace drape
