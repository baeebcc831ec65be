// `drape run`: simulate the scene headless and report.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/report.h"
#include "cli/scene_options.h"

namespace drape {

namespace {

// The grid when neither --grid nor --mesh is given: the seed's scene.
constexpr int kRunDefaultGrid = 500;

int run(const SceneOptions& opts, bool json_out) {
    auto fail = [](const std::string& why, int code) {
        std::cerr << "drape run: " << why << "\n";
        return code;
    };
    Result<SceneDesc> scene = scene_from_options(opts, kRunDefaultGrid);
    if (!scene) return fail(scene.error(), 2);
    std::vector<std::string> warnings;
    Result<ClothModel> cloth = build_cloth(scene.value(), &warnings);
    if (!cloth) return fail(cloth.error(), 2);
    Status colliders = load_colliders(scene.value(), &warnings);
    if (!colliders.ok()) return fail(colliders.error, 2);
    for (const std::string& w : warnings) std::cerr << "drape run: warning: " << w << "\n";
    std::string note;
    auto sim = create_simulation(scene.value(), cloth.take(), &note);
    if (!sim) return fail(sim.error(), 2);
    if (!note.empty()) std::cerr << "drape run: " << note << "\n";
    std::vector<double> frame_ms;
    Status st = run_frames(*sim.value(), opts.frames, frame_ms);
    if (!st.ok()) return fail(st.error, 1);
    nlohmann::json r = make_report(*sim.value(), frame_ms, note);
    add_contact_report(r, *sim.value());
    if (json_out)
        std::cout << r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
    else
        std::cout << format_report(r);
    return 0;
}

}  // namespace

void register_run_command(CLI::App& root, int& exit_code) {
    auto opts = std::make_shared<SceneOptions>();
    auto json_out = std::make_shared<bool>(false);
    opts->frames = 60;
    CLI::App* cmd = root.add_subcommand("run", "simulate the default scene headless and print a report");
    add_scene_options(cmd, *opts);
    cmd->add_flag("--json", *json_out, "print one JSON object");
    cmd->callback([opts, json_out, &exit_code]() { exit_code = run(*opts, *json_out); });
}

}  // namespace drape
