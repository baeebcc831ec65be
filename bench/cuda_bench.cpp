// drape_cuda_bench: times the CUDA backend's variants per grid size and mode (one JSON line
// each), and with --compare measures the largest position difference against the omp
// backend (bitwise equal to serial) after 10 and 60 frames. Not a test: a tool for
// scripts/gpu_check.sh, which runs it on a GPU host.
//
//   drape_cuda_bench --grids 100,500 --modes hybrid,coloring,tiled --variants launch,graph
//                    [--frames 100] [--warmup 10] [--compare] [--tile-sizes 8,16,32]
//                    [--self-collision] [--collision-radius R]
//
// --self-collision turns on the contact stage (timed as "collision" by the launch variant).
// --tile-sizes: the tiled mode once per tile side (default: the solver's default).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "drape/cloth_spec.h"
#include "drape/metrics.h"
#include "drape/simulation.h"

namespace {

using namespace drape;

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int usage(const char* msg) {
    std::fprintf(stderr, "drape_cuda_bench: %s\n", msg);
    return 2;
}

struct Options {
    std::vector<int> grids{100, 500};
    std::vector<std::string> modes{"hybrid"};
    std::vector<std::string> variants{"auto"};
    std::vector<int> tile_sizes{kDefaultTileSize};
    int frames = 100;
    int warmup = 10;
    bool compare = false;
    bool self_collision = false;
    float collision_radius = 0.0f;  // 0 = half the grid spacing
};

bool parse_ints(const std::string& s, std::vector<int>& out, int lo) {
    out.clear();
    for (const std::string& t : split(s)) {
        char* end = nullptr;
        long v = std::strtol(t.c_str(), &end, 10);
        if (end == t.c_str() || *end != '\0' || v < lo || v > 100000) return false;
        out.push_back(static_cast<int>(v));
    }
    return !out.empty();
}

void bench_variant(Simulation& sim, const Options& o, const std::string& variant, int grid) {
    SolverOptions options;
    options.cuda_variant = parse_cuda_variant(variant).value();  // checked in main
    Status st = sim.set_backend("cuda", options);
    if (!st.ok()) {
        std::fprintf(stderr, "drape_cuda_bench: %s\n", st.error.c_str());
        std::exit(2);
    }
    sim.reset();
    Solver& s = sim.solver();
    s.step(o.warmup);
    // Batched: all frames in one step() call (one sync at the end).
    const auto t0 = std::chrono::steady_clock::now();
    s.step(o.frames);
    const double batched = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
                           o.frames;
    const StageTimes batch_times = s.stage_times();
    // One frame per call, as an interactive front end steps (one sync per frame).
    std::vector<double> single, device;
    StageTimes stage_sum;
    for (int f = 0; f < o.frames; ++f) {
        s.step(1);
        const StageTimes t = s.stage_times();
        single.push_back(t.total_ms);
        double dev = 0.0;  // the frame's GPU time between CUDA events (all stages)
        for (int k = 0; k < static_cast<int>(Stage::Count); ++k) {
            stage_sum.ms[k] += t.ms[k] / o.frames;
            dev += t.ms[k];
        }
        device.push_back(dev);
    }
    const bool ok = s.finite();
    const std::vector<Vec3> x = sim.positions();
    const StretchError se = stretch_error(sim.model(), x);
    const PassPlan& plan = sim.plan();
    int jacobi_passes = 0, tiled_passes = 0;
    for (const Pass& p : plan.passes) {
        jacobi_passes += p.jacobi() ? 1 : 0;
        tiled_passes += p.tiled() ? 1 : 0;
    }
    const double solves = static_cast<double>(sim.model().num_constraints()) * sim.params().substeps;
    std::printf(
        "{\"bench\":\"cuda\",\"device\":\"%s\",\"grid\":%d,\"particles\":%d,\"constraints\":%d,\"mode\":\"%s\","
        "\"variant\":\"%s\",\"colors\":%d,\"passes\":%zu,\"jacobi_passes\":%d,\"tiled_passes\":%d,\"tile_size\":%d,"
        "\"substeps\":%d,\"frames\":%d,\"ms_per_frame\":%.5f,\"ms_per_frame_step1\":%.5f,\"fps\":%.1f,"
        "\"gsolves_per_s\":%.2f,\"device_ms_per_frame\":%.5f,\"device_ms_median\":%.5f,\"fused\":%s,"
        "\"stage_ms\":{\"integrate\":%.5f,\"colored\":%.5f,\"jacobi\":%.5f,\"velocity\":%.5f,\"normals\":%.5f,"
        "\"collision\":%.5f},\"self_collision\":%s,"
        "\"stretch_mean\":%.6g,\"stretch_max\":%.6g,\"finite\":%s,\"hash\":\"%s\"}\n",
        s.info().device.c_str(), grid, sim.model().num_particles(), sim.model().num_constraints(),
        to_string(sim.mode()), variant.c_str(), plan.num_colors, plan.passes.size(), jacobi_passes, tiled_passes,
        sim.mode() == SolveMode::Tiled ? sim.tile_size() : 0,
        sim.params().substeps, o.frames, batched, median(single), 1000.0 / batched, solves / batched / 1e6,
        batch_times.ms[0] / o.frames, median(device), batch_times.fused ? "true" : "false", stage_sum.ms[0], stage_sum.ms[1],
        stage_sum.ms[2], stage_sum.ms[3], stage_sum.ms[4], stage_sum.ms[5],
        sim.params().self_collision ? "true" : "false", se.mean, se.max, ok ? "true" : "false",
        hash_hex(state_hash(x)).c_str());
    std::fflush(stdout);
}

// `variant`: the one the GPU simulation runs.
void compare_with_omp(Simulation& gpu, int grid, const std::string& variant) {
    auto ref = Simulation::create(gpu.model(), gpu.params(), "omp", gpu.mode(), SolverOptions{}, gpu.hybrid_fraction(),
                                  gpu.tile_size());
    if (!ref.ok()) {
        std::fprintf(stderr, "drape_cuda_bench: omp: %s\n", ref.error().c_str());
        std::exit(2);
    }
    Simulation& cpu = *ref.value();
    gpu.reset();
    gpu.solver().step(10);
    cpu.solver().step(10);
    const double diff10 = max_abs_diff(gpu.positions(), cpu.positions());
    gpu.solver().step(50);
    cpu.solver().step(50);
    const double diff60 = max_abs_diff(gpu.positions(), cpu.positions());
    std::printf("{\"compare\":\"cuda-vs-omp\",\"grid\":%d,\"mode\":\"%s\",\"tile_size\":%d,\"variant\":\"%s\","
                "\"max_abs_dx_10\":%.9g,\"max_abs_dx_60\":%.9g,\"hash_equal_60\":%s}\n",
                grid, to_string(gpu.mode()), gpu.mode() == SolveMode::Tiled ? gpu.tile_size() : 0, variant.c_str(),
                diff10, diff60,
                state_hash(gpu.positions()) == state_hash(cpu.positions()) ? "true" : "false");
    std::fflush(stdout);
}

// The arguments into `o`; an error's text, or "" when they are good.
std::string parse_args(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
        if (a == "--grids") {
            if (!parse_ints(value(), o.grids, 1)) return "--grids wants sizes >= 1, e.g. 100,500";
        } else if (a == "--modes") {
            o.modes = split(value());
            for (const std::string& m : o.modes)
                if (!parse_mode(m)) return parse_mode(m).error();
        } else if (a == "--tile-sizes") {
            if (!parse_ints(value(), o.tile_sizes, kMinTileSize) ||
                *std::max_element(o.tile_sizes.begin(), o.tile_sizes.end()) > kMaxTileSize)
                return "--tile-sizes wants sides in " + std::to_string(kMinTileSize) + ".." +
                       std::to_string(kMaxTileSize) + ", e.g. 8,16,32";
        } else if (a == "--variants") {
            o.variants = split(value());
            for (const std::string& v : o.variants)
                if (!parse_cuda_variant(v)) return parse_cuda_variant(v).error();
        } else if (a == "--frames") {
            std::vector<int> v;
            if (!parse_ints(value(), v, 1) || v.size() != 1) return "--frames wants one count >= 1";
            o.frames = v[0];
        } else if (a == "--warmup") {
            std::vector<int> v;
            if (!parse_ints(value(), v, 0) || v.size() != 1) return "--warmup wants one count >= 0";
            o.warmup = v[0];
        } else if (a == "--compare") {
            o.compare = true;
        } else if (a == "--self-collision") {
            o.self_collision = true;
        } else if (a == "--collision-radius") {
            const std::string v = value();
            char* end = nullptr;
            o.collision_radius = std::strtof(v.c_str(), &end);
            if (v.empty() || *end != '\0' || !(o.collision_radius > 0.0f))
                return "--collision-radius wants a radius > 0 (m)";
        } else {
            return "unknown argument '" + a + "'";
        }
    }
    if (o.modes.empty() || o.variants.empty()) return "empty --modes or --variants";
    return "";
}

// Every mode (each tile size) and variant on one grid.
int bench_grid(const Options& o, int grid) {
    GridSpec g;
    g.nx = g.ny = grid;
    Result<ClothModel> model = build_grid(g);
    if (!model.ok()) return usage(model.error().c_str());
    SimParams params;
    params.self_collision = o.self_collision;
    params.collision_radius = o.collision_radius;
    auto sim = Simulation::create(model.take(), params, "cuda", parse_mode(o.modes[0]).value());
    if (!sim.ok()) return usage(sim.error().c_str());
    for (const std::string& m : o.modes) {
        const SolveMode mode = parse_mode(m).value();
        for (size_t k = 0; k < (mode == SolveMode::Tiled ? o.tile_sizes.size() : 1); ++k) {
            if (mode == SolveMode::Tiled) sim.value()->set_tile_size(o.tile_sizes[k]);
            sim.value()->set_mode(mode);
            for (const std::string& v : o.variants) bench_variant(*sim.value(), o, v, grid);
            if (o.compare) compare_with_omp(*sim.value(), grid, o.variants.back());
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    const std::string error = parse_args(argc, argv, o);
    if (!error.empty()) return usage(error.c_str());
    for (int grid : o.grids)
        if (const int rc = bench_grid(o, grid)) return rc;
    return 0;
}
