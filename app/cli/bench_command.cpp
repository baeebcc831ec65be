// `drape bench`: one JSON line per backend x mode x scene.
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.h"
#include "cli/report.h"
#include "cli/scene_options.h"

namespace drape {

static std::vector<std::string> split_list(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

void register_bench_command(CLI::App& root, int& exit_code) {
    auto opts = std::make_shared<SceneOptions>();
    auto backends = std::make_shared<std::string>("omp,serial");
    auto modes = std::make_shared<std::string>("jacobi,coloring,hybrid,seed");
    auto grids = std::make_shared<std::string>("100,200,500");
    auto meshes = std::make_shared<std::string>();
    auto warmup = std::make_shared<int>(2);
    opts->frames = 20;
    CLI::App* cmd = root.add_subcommand("bench", "time backends x modes x sizes; one JSON line per run");
    add_scene_options(cmd, *opts);
    // bench takes its scenes from the lists below, not from the single-scene options.
    for (const char* single : {"--grid", "--mesh", "--backend", "--mode"}) cmd->remove_option(cmd->get_option(single));
    cmd->add_option("--backends", *backends, "comma-separated backends")->capture_default_str();
    cmd->add_option("--modes", *modes, "comma-separated modes (seed = the seed demo's split)")
        ->capture_default_str();
    cmd->add_option("--grids", *grids, "comma-separated grid sizes (N or NXxNY)")->capture_default_str();
    cmd->add_option("--meshes", *meshes, "comma-separated OBJ files (instead of --grids)");
    cmd->add_option("--warmup", *warmup, "untimed frames before the timed ones")->capture_default_str();
    cmd->callback([=, &exit_code]() {
        if (*warmup < 0) {
            std::cerr << "drape bench: --warmup must be >= 0\n";
            exit_code = 2;
            return;
        }
        std::vector<std::string> scenes = meshes->empty() ? split_list(*grids) : split_list(*meshes);
        if (scenes.empty() || split_list(*backends).empty() || split_list(*modes).empty()) {
            std::cerr << "drape bench: empty --backends, --modes or --grids list\n";
            exit_code = 2;
            return;
        }
        // Validate every combination before running any, so bad input fails fast.
        for (const std::string& b : split_list(*backends))
            if (b != "serial" && b != "omp" && b != "cuda" && b != "auto") {
                std::cerr << "drape bench: unknown backend '" << b << "' (choose serial, omp, cuda or auto)\n";
                exit_code = 2;
                return;
            }
        for (const std::string& m : split_list(*modes))
            if (!parse_mode(m)) {
                std::cerr << "drape bench: " << parse_mode(m).error() << "\n";
                exit_code = 2;
                return;
            }
        if (meshes->empty())
            for (const std::string& g : scenes)
                if (!parse_grid(g, 100)) {
                    std::cerr << "drape bench: " << parse_grid(g, 100).error() << "\n";
                    exit_code = 2;
                    return;
                }
        exit_code = 0;
        for (const std::string& scene_name : scenes) {
            SceneOptions o = *opts;
            (meshes->empty() ? o.grid : o.mesh) = scene_name;
            for (const std::string& b : split_list(*backends)) {
                for (const std::string& m : split_list(*modes)) {
                    o.backend = b;
                    o.mode = m;
                    Result<SceneSetup> scene = build_scene(o, 100);
                    if (!scene) {
                        std::cerr << "drape bench: " << scene.error() << "\n";
                        exit_code = 2;
                        return;
                    }
                    std::string note;
                    auto sim = make_simulation(scene.value(), o, &note);
                    if (!sim) {
                        std::cerr << "drape bench: " << sim.error() << "\n";
                        exit_code = 2;
                        return;
                    }
                    std::vector<double> ms;
                    Status st = run_frames(*sim.value(), *warmup, ms);
                    if (st.ok()) st = run_frames(*sim.value(), o.frames, ms);
                    if (!st.ok()) {
                        std::cerr << "drape bench: " << b << "/" << m << "/" << scene_name << ": " << st.error << "\n";
                        exit_code = 1;
                        continue;
                    }
                    nlohmann::json r = make_report(*sim.value(), ms, note);
                    r["warmup"] = *warmup;
                    r["frames"] = o.frames;  // timed frames (the warmup ran before them)
                    std::cout << r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
                }
            }
        }
    });
}

}  // namespace drape
