// `drape bench`: one JSON line per backend x mode x scene.
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.h"
#include "cli/int_option.h"
#include "cli/report.h"
#include "cli/scene_options.h"

namespace drape {

namespace {

constexpr int kBenchDefaultGrid = 100;  // never used: every bench scene names its size

struct BenchOptions {
    SceneOptions scene;
    std::string backends = "omp,serial";
    std::string modes = "jacobi,coloring,hybrid,seed";
    std::string grids = "100,200,500";
    std::string meshes;
    int warmup = 2;

    /// The scenes to run: the meshes if given, else the grids.
    bool use_meshes() const { return !meshes.empty(); }
};

std::vector<std::string> split_list(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

// "" when every combination can run; checked before any runs, so bad input fails fast.
std::string check_lists(const BenchOptions& o) {
    if (o.warmup < 0) return "--warmup must be >= 0";
    const std::vector<std::string> scenes = split_list(o.use_meshes() ? o.meshes : o.grids);
    if (scenes.empty() || split_list(o.backends).empty() || split_list(o.modes).empty())
        return "empty --backends, --modes or --grids list";
    for (const std::string& b : split_list(o.backends))
        if (!check_backend_option(b).empty()) return check_backend_option(b);
    for (const std::string& m : split_list(o.modes))
        if (!check_mode_option(m).empty()) return check_mode_option(m);
    if (!o.use_meshes())
        for (const std::string& g : scenes)
            if (!parse_grid(g, kBenchDefaultGrid)) return parse_grid(g, kBenchDefaultGrid).error();
    return "";
}

// One backend x mode x scene: prints its JSON line. 0, 1 (the run failed: non-finite) or 2
// (the scene cannot be set up).
int bench_one(const BenchOptions& o, SceneOptions so) {
    const std::string what = so.backend + "/" + so.mode + "/" + (o.use_meshes() ? so.mesh : so.grid);
    Result<SceneDesc> scene = scene_from_options(so, kBenchDefaultGrid);
    Result<ClothModel> cloth = scene ? build_cloth(scene.value()) : Result<ClothModel>::failure(scene.error());
    std::string note;
    auto sim = cloth ? create_simulation(scene.value(), cloth.take(), &note)
                     : Result<std::unique_ptr<Simulation>>::failure(cloth.error());
    if (!sim) {
        std::cerr << "drape bench: " << sim.error() << "\n";
        return 2;
    }
    std::vector<double> ms;
    Status st = run_frames(*sim.value(), o.warmup, ms);
    if (st.ok()) st = run_frames(*sim.value(), so.frames, ms);
    if (!st.ok()) {
        std::cerr << "drape bench: " << what << ": " << st.error << "\n";
        return 1;
    }
    nlohmann::json r = make_report(*sim.value(), ms, note);
    r["warmup"] = o.warmup;
    r["frames"] = so.frames;  // timed frames (the warmup ran before them)
    std::cout << r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
    return 0;
}

int run_bench(const BenchOptions& o) {
    const std::string bad = check_lists(o);
    if (!bad.empty()) {
        std::cerr << "drape bench: " << bad << "\n";
        return 2;
    }
    int exit_code = 0;
    for (const std::string& scene : split_list(o.use_meshes() ? o.meshes : o.grids))
        for (const std::string& b : split_list(o.backends))
            for (const std::string& m : split_list(o.modes)) {
                SceneOptions so = o.scene;
                (o.use_meshes() ? so.mesh : so.grid) = scene;
                so.backend = b;
                so.mode = m;
                const int code = bench_one(o, so);
                if (code == 2) return 2;
                if (code != 0) exit_code = code;
            }
    return exit_code;
}

}  // namespace

void register_bench_command(CLI::App& root, int& exit_code) {
    auto o = std::make_shared<BenchOptions>();
    o->scene.frames = 20;
    CLI::App* cmd = root.add_subcommand("bench", "time backends x modes x sizes; one JSON line per run");
    add_scene_options(cmd, o->scene);
    // bench takes its scenes from the lists below, not from the single-scene options.
    for (const char* single : {"--grid", "--mesh", "--backend", "--mode"}) cmd->remove_option(cmd->get_option(single));
    cmd->add_option("--backends", o->backends, "comma-separated backends")->capture_default_str();
    cmd->add_option("--modes", o->modes, "comma-separated modes (seed = the seed demo's split)")
        ->capture_default_str();
    cmd->add_option("--grids", o->grids, "comma-separated grid sizes (N or NXxNY)")->capture_default_str();
    cmd->add_option("--meshes", o->meshes, "comma-separated OBJ files (instead of --grids)");
    add_int_option(cmd, "--warmup", o->warmup, "untimed frames before the timed ones");
    cmd->callback([o, &exit_code]() { exit_code = run_bench(*o); });
}

}  // namespace drape
