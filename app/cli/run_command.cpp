// `drape run`: simulate the scene headless and report; optionally export the frames (OBJ
// sequence, USD stage) as they are simulated.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/int_option.h"
#include "cli/interrupt.h"
#include "cli/progress.h"
#include "cli/report.h"
#include "cli/scene_options.h"
#include "drape/export.h"
#include "drape/scene_file.h"

namespace drape {

namespace {

struct RunOptions {
    SceneOptions scene;
    ExportSpec exports;
    bool json = false;
    bool quiet = false;
};

int fail(const std::string& why, int code) {
    std::cerr << "drape run: " << why << "\n";
    return code;
}

// What was exported, for the report.
nlohmann::json export_report(const ExportSpec& spec, const FrameExporter& e) {
    nlohmann::json x = {{"every", spec.every}, {"frames", e.frames_written()},
                        {"first_frame", e.first_frame()}, {"last_frame", e.last_frame()}};
    if (!spec.obj_dir.empty()) x["obj_dir"] = spec.obj_dir;
    if (!spec.usd_path.empty()) x["usd"] = spec.usd_path;
    return x;
}

// The frames, exported and shown as they go, until done, failed or interrupted. Returns the
// simulation's status; `interrupted` says whether Ctrl-C stopped it.
Status simulate(Simulation& sim, const RunOptions& o, FrameExporter* exporter, std::vector<double>& frame_ms,
                std::vector<double>& wall_ms, bool& interrupted) {
    InterruptScope ctrl_c;
    Progress progress = Progress::for_stderr("drape run", o.scene.frames, !o.quiet);
    FrameHooks hooks;
    if (exporter)
        hooks.after_frame = [exporter](const Simulation& s) {
            return exporter->wants(s.frame()) ? exporter->write(s.frame(), s.positions()) : Status::success();
        };
    hooks.stop = [] { return InterruptScope::requested(); };
    hooks.progress = [&progress](int done) { progress.update(done); };
    Status st = run_frames(sim, o.scene.frames, frame_ms, hooks, &wall_ms);
    progress.finish();
    interrupted = InterruptScope::requested();
    return st;
}

int run(const RunOptions& o) {
    std::string default_note;
    Result<SceneDesc> scene = scene_from_options(o.scene, kBackendAwareGrid, &default_note);
    if (!scene) return fail(scene.error(), 2);
    Status exportable = check_export(o.exports);
    if (!exportable.ok()) return fail(exportable.error, 2);
    if (o.exports.any() && o.scene.frames / o.exports.every == 0)
        return fail("nothing to export: --frames " + std::to_string(o.scene.frames) + " is below --every " +
                    std::to_string(o.exports.every), 2);
    std::vector<std::string> warnings;
    Result<ClothModel> cloth = build_cloth(scene.value(), &warnings);
    if (!cloth) return fail(cloth.error(), 2);
    Status colliders = load_colliders(scene.value(), &warnings);
    if (!colliders.ok()) return fail(colliders.error, 2);
    for (const std::string& w : warnings) std::cerr << "drape run: warning: " << w << "\n";
    std::string note;
    auto sim = create_simulation(scene.value(), cloth.take(), &note);
    if (!sim) return fail(sim.error(), 2);
    if (!default_note.empty()) note += (note.empty() ? "" : "; ") + default_note;
    if (!note.empty()) std::cerr << "drape run: " << note << "\n";
    Simulation& s = *sim.value();
    std::unique_ptr<FrameExporter> exporter;
    if (o.exports.any()) {
        auto opened = FrameExporter::open(o.exports, s.model(), s.params());
        if (!opened) return fail(opened.error(), 2);
        exporter = opened.take();
    }

    std::vector<double> frame_ms, wall_ms;
    bool interrupted = false;
    Status st = simulate(s, o, exporter.get(), frame_ms, wall_ms, interrupted);
    Status finished = exporter ? exporter->finish() : Status::success();  // what was written stays usable
    if (!st.ok()) return fail(st.error, 1);
    if (!finished.ok()) return fail(finished.error, 1);
    if (interrupted)
        std::cerr << "drape run: interrupted at frame " << s.frame() << " of " << o.scene.frames << "\n";

    nlohmann::json r = run_report(s, frame_ms, wall_ms, note, scene.value(), o.scene.frames, interrupted);
    if (exporter) r["exported"] = export_report(o.exports, *exporter);
    if (o.json)
        std::cout << r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
    else
        std::cout << format_report(r);
    return interrupted ? kInterruptedExitCode : 0;
}

}  // namespace

void register_run_command(CLI::App& root, int& exit_code) {
    auto o = std::make_shared<RunOptions>();
    o->scene.frames = 60;
    CLI::App* cmd = root.add_subcommand("run", "simulate the scene headless, print a report, export the frames");
    add_scene_options(cmd, o->scene);
    cmd->add_flag("--json", o->json, "print one JSON object (its scene_file replays the run with --scene)");
    cmd->add_flag("-q,--quiet", o->quiet, "no progress line");
    cmd->add_option("--export-obj", o->exports.obj_dir, "write every exported frame as DIR/cloth_NNNN.obj")
        ->type_name("DIR");
    cmd->add_option("--export-usd", o->exports.usd_path, "write the exported frames as one USD stage (.usda)")
        ->type_name("FILE.usda");
    add_int_option(cmd, "--every", o->exports.every, "export frames K, 2K, ... (with --export-obj / --export-usd)");
    cmd->callback([o, cmd, &exit_code]() {
        if (cmd->get_option("--every")->count() > 0 && !o->exports.any())
            exit_code = fail("--every applies to --export-obj and --export-usd", 2);
        else
            exit_code = run(*o);
    });
}

}  // namespace drape
