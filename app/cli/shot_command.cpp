// `drape shot`: simulate N frames headless and render through OSMesa: the last frame as one
// image (PNG or JPEG by its name), or every K-th frame as a numbered PNG sequence (--out DIR/)
// and / or a video (--video, through ffmpeg). Every check that can fail runs before the
// simulation does, so bad input costs nothing and leaves nothing behind; files are written
// to temporary names and renamed.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/int_option.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "cli/report.h"
#include "cli/scene_options.h"
#include "cli/view_choice.h"
#include "drape/export.h"
#include "drape/printable.h"
#include "platform/frame_memory.h"
#include "platform/osmesa_platform.h"
#include "render/video.h"
#include "viewer/still.h"

namespace drape {

namespace {

// Small enough that a software renderer and one CPU core draw it in well under a second.
constexpr int kDefaultShotGrid = 40;

// Without --size: small enough for a scene shot to take well under a second; with --ui, the
// window's default size, which the panels are laid out for. A video defaults to that size too:
// 720p plays at full size on any screen or site without being scaled up (320x240 was a
// thumbnail), and llvmpipe draws it in tens of milliseconds a frame.
constexpr const char* kDefaultShotSize = "320x240";
constexpr const char* kDefaultUiShotSize = "1280x720";
constexpr const char* kDefaultVideoSize = "1280x720";

struct ShotOptions {
    SceneOptions scene;
    std::string out;
    std::string video;
    int every = 1;
    bool every_given = false;
    std::string size;  // "" = the default for the view
    StillView view;
    ViewChoice choice;  // --view, --strain-range
    bool quiet = false;

    /// --out DIR/: a numbered sequence instead of one image.
    bool sequence() const { return !out.empty() && out.back() == '/'; }
    /// Frames K, 2K, ... go to a sequence or a video.
    bool recording() const { return sequence() || !video.empty(); }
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

// The outputs, checked before anything runs.
Status check_outputs(const ShotOptions& o) {
    if (o.out.empty() && o.video.empty()) return Status::failure("give --out FILE.png|FILE.jpg|DIR/ or --video FILE.mp4");
    if (o.every < 1) return Status::failure("--every must be >= 1");
    if (o.every_given && !o.recording()) return Status::failure("--every applies to a sequence (--out DIR/) or --video");
    if (o.recording() && o.scene.frames / o.every == 0)
        return Status::failure("nothing to record: --frames " + std::to_string(o.scene.frames) + " is below --every " +
                               std::to_string(o.every));
    if (o.sequence()) {
        Status s = check_output_folder(o.out);
        if (!s.ok()) return Status::failure("--out " + s.error);
    } else if (!o.out.empty()) {
        Status s = check_writable(o.out);
        if (!s.ok()) return s;
        Result<ImageFormat> f = image_format_for(o.out);
        if (!f) return Status::failure("--out: " + f.error());
    }
    return o.video.empty() ? Status::success() : check_video(o.video);
}

std::string sequence_name(long long frame) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%04lld.png", frame);
    return buf;
}

// Frames K, 2K, ... N into the sequence and / or the video; the last frame into a single --out.
// Returns the exit code; `recorded` counts the images.
int record(const ShotOptions& o, StillSequence& seq, const std::pair<int, int>& size, int& recorded) {
    std::unique_ptr<VideoWriter> video;
    if (!o.video.empty()) {
        auto v = VideoWriter::open(o.video, size.first, size.second,
                                   frames_per_second(seq.simulation().params().frame_dt) / o.every);
        if (!v) return fail(v.error());
        video = v.take();
    }
    if (o.sequence()) {
        Status made = make_output_folder(o.out);
        if (!made.ok()) return fail("--out " + made.error);
    }
    InterruptScope ctrl_c;
    Progress progress = Progress::for_stderr("drape shot", o.scene.frames, !o.quiet);
    Result<Image> image = Result<Image>::failure("no frame rendered");
    int f = 0;
    while (f < o.scene.frames && !InterruptScope::requested()) {
        Status stepped = seq.step(1);
        if (!stepped.ok()) return fail(stepped.error, 1);
        ++f;
        if (f % o.every == 0) {
            image = seq.render();
            if (!image) return fail(image.error());
            Status wrote = o.sequence() ? write_png_atomic(o.out + sequence_name(f), image.value()) : Status::success();
            if (wrote.ok() && video) wrote = video->add(image.value());
            if (!wrote.ok()) return fail(wrote.error, 1);
            ++recorded;
        }
        progress.update(f);
    }
    progress.finish();
    Status done = video ? video->finish() : Status::success();
    if (!done.ok()) return fail(done.error, 1);
    if (!o.out.empty() && !o.sequence()) {
        if (f % o.every != 0) image = seq.render();
        Status wrote = image ? write_image_atomic(o.out, image.value()) : Status::failure(image.error());
        if (!wrote.ok()) return fail(wrote.error);
    }
    if (InterruptScope::requested()) {
        std::fprintf(stderr, "drape shot: interrupted at frame %d of %d\n", f, o.scene.frames);
        return kInterruptedExitCode;
    }
    return 0;
}

// What a shot runs on, made once every check has passed.
struct ShotSetup {
    std::pair<int, int> size;
    SceneDesc scene;
    std::unique_ptr<OsmesaPlatform> platform;
    std::unique_ptr<Simulation> sim;
    std::string note;  // why this backend (create_simulation's note)
};

// Every check that can fail, then the context and the simulation. Returns 0 with `s` set up,
// or the exit code after one line on stderr.
int set_up_shot(const ShotOptions& o, ShotSetup& s) {
    const std::string size_text = !o.size.empty() ? o.size
                                  : o.view.ui        ? kDefaultUiShotSize
                                  : !o.video.empty() ? kDefaultVideoSize
                                                     : kDefaultShotSize;
    auto size = parse_size(size_text);
    if (!size) return fail(size.error());
    s.size = size.value();
    Status outputs = check_outputs(o);
    if (!outputs.ok()) return fail(outputs.error);
    // The frame and one image being encoded (a sequence or a video holds one recorded frame at a time).
    const auto [width, height] = s.size;
    Status memory = check_frame_memory(width, height, kOffscreenFrameBytesPerPixel + kScreenshotBytesPerPixel,
                                       "--size " + size_text);
    if (!memory.ok()) return fail(memory.error, kExitOutOfMemory);
    Result<SceneDesc> scene = scene_from_options(o.scene, kDefaultShotGrid);
    if (!scene) return fail(scene.error());
    s.scene = scene.take();
    Result<ClothModel> cloth = build_cloth(s.scene);
    if (!cloth) return fail(cloth.error());
    Status colliders = load_colliders(s.scene);
    if (!colliders.ok()) return fail(colliders.error);
    // The context before the simulation: a machine without OSMesa fails in milliseconds.
    auto platform = OsmesaPlatform::create(width, height);
    if (!platform) return fail(platform.error());
    s.platform = platform.take();
    auto sim = create_simulation(s.scene, cloth.take(), &s.note);
    if (!sim) return fail(sim.error());
    s.sim = sim.take();
    return 0;
}

// Simulates --frames and writes the images: the recorded frames (record), or the last one.
// Returns the exit code; `recorded` counts the recorded images. The viewer takes the simulation.
int shoot(const ShotOptions& o, ShotSetup& s, int& recorded) {
    ViewerConfig config;
    config.scene = s.scene;
    config.backend_note = s.note;
    if (o.recording()) {
        auto seq = StillSequence::create(std::move(s.sim), *s.platform, o.view, config);
        if (!seq) return fail(seq.error());
        return record(o, *seq.value(), s.size, recorded);
    }
    Status stepped = s.sim->step(o.scene.frames);
    if (!stepped.ok()) return fail(stepped.error, 1);
    auto image = render_still(std::move(s.sim), *s.platform, o.view, config);
    if (!image) return fail(image.error());
    Status wrote = write_image_atomic(o.out, image.value());
    if (!wrote.ok()) return fail(wrote.error);
    return 0;
}

// What was written: "6 frames (every 10) to DIR/frame_0010.png .. and v.mp4", or the image.
std::string written(const ShotOptions& o, int recorded) {
    std::string what;
    if (o.recording()) {
        what = counted(recorded, "frame") + " (every " + std::to_string(o.every) + ") to ";
        if (o.sequence()) what += o.out + sequence_name(o.every) + " ..";
        if (!o.video.empty()) what += (o.sequence() ? " and " : "") + o.video;
        if (!o.out.empty() && !o.sequence()) what += ", the last to ";
    }
    if (!o.out.empty() && !o.sequence()) what += o.out;
    return what;
}

int run_shot(const ShotOptions& o) {
    ShotSetup s;
    int code = set_up_shot(o, s);
    if (code != 0) return code;
    // Named before the viewer takes the simulation.
    const std::string backend = s.sim->solver().info().name;
    const std::string mode = to_string(s.sim->mode());
    int recorded = 0;
    code = shoot(o, s, recorded);
    if ((code != 0 && code != kInterruptedExitCode) || o.quiet) return code;
    // The frames simulated, which a sequence or a video (every K-th) holds fewer of.
    std::printf("wrote %s (%dx%d, %s simulated, %s %s, %s)%s%s\n", written(o, recorded).c_str(), s.size.first,
                s.size.second, counted(o.scene.frames, "frame").c_str(), backend.c_str(), mode.c_str(),
                s.platform->description().c_str(), s.note.empty() ? "" : "; ", s.note.c_str());
    return code;
}

}  // namespace

void register_shot_command(CLI::App& root, int& exit_code) {
    auto opts = std::make_shared<ShotOptions>();
    opts->scene.frames = 60;
    CLI::App* cmd = root.add_subcommand(
        "shot", "Simulate N frames and render off-screen (OSMesa, no display): the last frame, a sequence or a video");
    add_scene_options(cmd, opts->scene);
    cmd->add_option("--out", opts->out,
                    "FILE.png or FILE.jpg: the last frame; DIR/ (ending in /): frames K, 2K, ... as DIR/frame_NNNN.png");
    cmd->add_option("--video", opts->video, "FILE.mp4 (.mov, .mkv): frames K, 2K, ... through ffmpeg, in real time");
    CLI::Option* every = add_int_option(cmd, "--every", opts->every, "with DIR/ or --video: every K-th frame");
    cmd->add_option("--size", opts->size,
                    std::string("image size WxH (default ") + kDefaultShotSize + "; with --ui or --video " +
                        kDefaultUiShotSize + ")")
        ->check(CLI::Validator([](std::string& v) { return v.empty() ? std::string("must not be empty") : ""; },
                               "WxH"));
    cmd->add_flag("--ui", opts->view.ui, "draw the ImGui panels");
    cmd->add_flag("--wireframe", opts->view.wireframe, "draw the cloth as wireframe");
    cmd->add_flag("--pass-view", opts->view.pass_colors, "paint the cloth by solver pass");
    add_view_choice(cmd, opts->choice);
    cmd->add_flag("-q,--quiet", opts->quiet, "print nothing on success, no progress line");
    cmd->callback([opts, every, &exit_code]() {
        opts->every_given = every->count() > 0;
        ViewToggles t{opts->view.wireframe, opts->view.pass_colors, false, kDefaultStrainRange};
        apply_view_choice(opts->choice, t);
        opts->view.wireframe = t.wireframe;
        opts->view.pass_colors = t.pass_view;
        opts->view.strain = t.strain;
        opts->view.strain_range = t.strain_range;
        exit_code = run_shot(*opts);
    });
}

}  // namespace drape
