// The Scene panel's presets and what they cost on this machine before they run.
#include <filesystem>

#include "drape/scene_file.h"
#include "viewer/panels.h"

namespace drape {

namespace {

// A grid of n x n cells of `spacing` over the default parameters.
Preset grid_preset(const char* name, int n, float spacing) {
    Preset p;
    p.name = name;
    p.scene.grid.nx = p.scene.grid.ny = n;
    p.scene.grid.spacing = spacing;
    return p;
}

// The example scene file named `file` among `files`, as preset `name` (none when not there).
void add_file_preset(const char* name, const char* file, const std::vector<std::string>& files,
                     std::vector<Preset>& out) {
    for (const std::string& f : files) {
        if (std::filesystem::path(f).filename() != file) continue;
        Result<SceneDesc> scene = load_scene_file(f);
        if (!scene) return;
        Preset p;
        p.name = name;
        p.file = f;
        p.scene = scene.value();
        out.push_back(p);
        return;
    }
}

// Constraints of a grid of nx x ny cells (build_grid's counts).
long long grid_constraints(long long nx, long long ny) {
    return nx * (ny + 1) + (nx + 1) * ny + 2 * nx * ny + (nx + 1) * (ny - 1) + (ny + 1) * (nx - 1);
}

// Constraint solves of one frame (all substeps), self-collision weighted; 0 for a mesh.
double solves_per_frame(const SceneDesc& s, long long constraints) {
    return static_cast<double>(constraints) * s.params.substeps *
           (s.params.self_collision ? kSelfCollisionCostFactor : 1.0);
}

}  // namespace

std::vector<Preset> make_presets(const std::vector<std::string>& scene_files) {
    std::vector<Preset> out;
    add_file_preset("lecture 500x500", "lecture.json", scene_files, out);
    out.push_back(grid_preset("CPU drape 100x100", 100, 0.05f));  // the lecture's 5 m cloth, CPU-sized
    out.push_back(grid_preset("small fast", 40, 0.05f));          // 2 m: drapes over the 1 m sphere
    add_file_preset("flag", "flag.json", scene_files, out);
    add_file_preset("table cloth", "table_cloth.json", scene_files, out);
    return out;
}

double estimate_frame_ms(const SceneDesc& scene, const Simulation& running, const Stats& stats) {
    if (!scene.mesh_path.empty()) return 0.0;
    const double wanted =
        solves_per_frame(scene, grid_constraints(scene.grid.nx, scene.grid.ny) * std::max(scene.copies.count, 1));
    SceneDesc now;
    now.params = running.params();
    const double measured = solves_per_frame(now, running.model().num_constraints());
    // Solves per millisecond: as measured on the running cloth, else the documented rate.
    const double rate = stats.sim_ms > 0.0 && measured > 0.0
                            ? measured / stats.sim_ms
                            : (stats.backend.name == "cuda" ? kCudaSolvesPerSecond : kCpuSolvesPerSecond) / 1000.0;
    return wanted / rate;
}

}  // namespace drape
