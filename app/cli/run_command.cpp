// `drape run`: simulate the scene headless and report.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/report.h"
#include "cli/scene_options.h"

namespace drape {

void register_run_command(CLI::App& root, int& exit_code) {
    auto opts = std::make_shared<SceneOptions>();
    auto json_out = std::make_shared<bool>(false);
    opts->frames = 60;
    CLI::App* cmd = root.add_subcommand("run", "simulate the default scene headless and print a report");
    add_scene_options(cmd, *opts);
    cmd->add_flag("--json", *json_out, "print one JSON object");
    cmd->callback([opts, json_out, &exit_code]() {
        Result<SceneSetup> scene = build_scene(*opts, 500);
        if (!scene) {
            std::cerr << "drape run: " << scene.error() << "\n";
            exit_code = 2;
            return;
        }
        for (const std::string& w : scene.value().warnings) std::cerr << "drape run: warning: " << w << "\n";
        std::string note;
        auto sim = make_simulation(scene.value(), *opts, &note);
        if (!sim) {
            std::cerr << "drape run: " << sim.error() << "\n";
            exit_code = 2;
            return;
        }
        if (!note.empty()) std::cerr << "drape run: " << note << "\n";
        std::vector<double> frame_ms;
        Status st = run_frames(*sim.value(), opts->frames, frame_ms);
        if (!st.ok()) {
            std::cerr << "drape run: " << st.error << "\n";
            exit_code = 1;
            return;
        }
        nlohmann::json r = make_report(*sim.value(), frame_ms, note);
        if (*json_out)
            std::cout << r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
        else
            std::cout << format_report(r);
        exit_code = 0;
    });
}

}  // namespace drape
