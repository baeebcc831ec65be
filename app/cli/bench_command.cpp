// `drape bench`: one run per backend x mode x scene: a table row on a terminal, a JSON line
// with --json or when the output is piped.
#include <unistd.h>

#include <cstdio>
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

// Every mode, as --modes takes them.
std::string every_mode() {
    std::string out;
    for (SolveMode m : solve_modes()) out += (out.empty() ? "" : ",") + std::string(to_string(m));
    return out;
}

struct BenchOptions {
    SceneOptions scene;
    std::string backends = "omp,serial";
    std::string modes = every_mode();
    std::string grids = "100,200,500";
    std::string meshes;
    int warmup = 2;
    bool json = false;  // JSON lines even on a terminal (a pipe always gets them)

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

// The table's columns: what a row says, in the report's keys.
void print_table_header() {
    std::printf("%-7s %-8s %-22s %9s %6s %11s %10s %11s\n", "backend", "mode", "scene", "particles", "passes",
                "ms/frame", "Msolves/s", "stretch");
    std::fflush(stdout);
}

void print_table_row(const nlohmann::json& r, const std::string& scene) {
    std::printf("%-7s %-8s %-22s %9d %6zu %11.3f %10.1f %11.3e\n", r["backend"].get<std::string>().c_str(),
                r["mode"].get<std::string>().c_str(), scene.substr(0, 22).c_str(), r["particles"].get<int>(),
                r["passes"].size(), r["ms_per_frame"].get<double>(), r["constraint_solves_per_s"].get<double>() * 1e-6,
                r["stretch_error_mean"].get<double>());
    std::fflush(stdout);
}

// One backend x mode x scene: prints its JSON line or table row. 0, 1 (the run failed: non-finite) or 2
// (the scene cannot be set up).
int bench_one(const BenchOptions& o, SceneOptions so) {
    const std::string what = so.backend + "/" + so.mode + "/" + (o.use_meshes() ? so.mesh : so.grid);
    Result<SceneDesc> scene = scene_from_options(so, kBenchDefaultGrid);
    Result<ClothModel> cloth = scene ? build_cloth(scene.value()) : Result<ClothModel>::failure(scene.error());
    if (cloth) {
        Status colliders = load_colliders(scene.value());
        if (!colliders.ok()) cloth = Result<ClothModel>::failure(colliders.error);
    }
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
    if (o.json)
        std::cout << r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
    else
        print_table_row(r, r["scene"].get<std::string>());
    return 0;
}

int run_bench(const BenchOptions& o) {
    const std::string bad = check_lists(o);
    if (!bad.empty()) {
        std::cerr << "drape bench: " << bad << "\n";
        return 2;
    }
    int exit_code = 0;
    if (!o.json) print_table_header();
    for (const std::string& scene : split_list(o.use_meshes() ? o.meshes : o.grids))
        for (const std::string& b : split_list(o.backends))
            for (const std::string& m : split_list(o.modes)) {
                SceneOptions so = o.scene;
                (o.use_meshes() ? so.mesh : so.grid) = scene;
                so.backend = b;
                so.mode = m;
                so.also_given = {o.use_meshes() ? "--mesh" : "--grid", "--backend", "--mode"};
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
    CLI::App* cmd = root.add_subcommand("bench", "time backends x modes x sizes: a table, or JSON lines (--json, or piped)");
    add_scene_options(cmd, o->scene);
    // bench takes its scenes from the lists below, not from the single-scene options.
    for (const char* single : {"--scene", "--grid", "--mesh", "--backend", "--mode"}) cmd->remove_option(cmd->get_option(single));
    cmd->add_option("--backends", o->backends, "comma-separated backends")->capture_default_str();
    cmd->add_option("--modes", o->modes, "comma-separated modes (seed = the seed demo's split)")
        ->capture_default_str();
    cmd->add_option("--grids", o->grids, "comma-separated grid sizes (N or NXxNY)")->capture_default_str();
    cmd->add_option("--meshes", o->meshes, "comma-separated OBJ files (instead of --grids)");
    add_int_option(cmd, "--warmup", o->warmup, "untimed frames before the timed ones");
    cmd->add_flag("--json", o->json, "one JSON line per run (the default when stdout is not a terminal)");
    cmd->callback([o, &exit_code]() {
        o->json = o->json || isatty(STDOUT_FILENO) != 1;
        exit_code = run_bench(*o);
    });
}

}  // namespace drape
