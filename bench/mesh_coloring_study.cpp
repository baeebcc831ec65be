// Coloring and mode study on meshes (not a test): prints the tables of docs/BENCHMARKS.md
// (## Meshes). For each mesh: colors and size distribution per coloring order, then per mode
// and coloring the median ms/frame and the stretch error after draping, then a sweep of the
// hybrid threshold.
//   drape_mesh_study [--frames N] [--threads T] [--backend omp] mesh.obj...
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "drape/coloring.h"
#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/plan.h"
#include "drape/solver.h"
#include "drape/tunables.h"
#include "edge_coloring.h"

namespace {

using namespace drape;

struct Options {
    int frames = 60;
    int threads = 0;
    std::string backend = "omp";
    std::vector<std::string> meshes;
};

std::string size_summary(const Coloring& c) {
    std::vector<int> s = c.sizes();
    std::sort(s.begin(), s.end(), std::greater<int>());
    std::string out;
    const size_t n = s.size();
    for (size_t i = 0; i < n; ++i) {
        if (n > 12 && i == 6) {
            out += "... ";
            i = n - 4;
        }
        out += std::to_string(s[i]) + (i + 1 < n ? " " : "");
    }
    return out;
}

// Colors below the hybrid threshold and the constraints they hold.
void tail(const Coloring& c, double fraction, int* colors, long long* constraints) {
    const double threshold = fraction * static_cast<double>(c.color.size());
    *colors = 0;
    *constraints = 0;
    for (int s : c.sizes())
        if (static_cast<double>(s) < threshold) {
            ++*colors;
            *constraints += s;
        }
}

struct RunResult {
    double ms = 0.0;      // median wall ms per frame
    double ms_min = 0.0;  // fastest frame (wall): the least disturbed on a shared machine
    double cpu_ms = 0.0;  // median CPU time of this thread per frame (serial: the work alone)
    StretchError err;     // after the last frame
    double depth = 0.0;   // deepest into the sphere
    bool finite = true;
    int colored_passes = 0, jacobi_size = 0;
};

// CPU time of the calling thread: unlike wall time, not inflated when other processes
// share the cores (for the serial backend it is the whole solve).
double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

RunResult run(const ClothModel& m, const Coloring& c, SolveMode mode, float fraction, const Options& o) {
    RunResult r;
    const PassPlan plan = make_plan(m, c, mode, fraction);
    for (const Pass& p : plan.passes) {
        if (p.independent) ++r.colored_passes;
        else r.jacobi_size += p.size();
    }
    SolverOptions so;
    so.threads = o.threads;
    Result<std::unique_ptr<Solver>> s = create_solver(o.backend, so);
    if (!s) {
        std::fprintf(stderr, "%s\n", s.error().c_str());
        std::exit(2);
    }
    const SimParams params;
    s.value()->load(m, plan, params);
    std::vector<double> ms, cpu;
    for (int f = 0; f < o.frames; ++f) {
        const double c0 = thread_cpu_ms();
        const auto t0 = std::chrono::steady_clock::now();
        s.value()->step(1);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        cpu.push_back(thread_cpu_ms() - c0);
        if (!s.value()->finite()) {
            r.finite = false;
            break;
        }
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    r.ms = ms[ms.size() / 2];
    r.ms_min = ms[0];
    r.cpu_ms = cpu[cpu.size() / 2];
    std::vector<Vec3> x;
    s.value()->get_positions(x);
    if (r.finite) {
        r.err = stretch_error(m, x);
        r.depth = position_stats(x, params).max_sphere_depth;
    }
    return r;
}

void print_run(const char* mode, const char* coloring, const RunResult& r) {
    if (!r.finite)
        std::printf("| %s | %s | %d | %d | %.1f | %.1f / %.1f | diverged (NaN) | | |\n", mode, coloring,
                    r.colored_passes, r.jacobi_size, r.cpu_ms, r.ms_min, r.ms);
    else
        std::printf("| %s | %s | %d | %d | %.1f | %.1f / %.1f | %.2e | %.2e | %.1e |\n", mode, coloring,
                    r.colored_passes, r.jacobi_size, r.cpu_ms, r.ms_min, r.ms, r.err.mean, r.err.max, r.depth);
    std::fflush(stdout);
}

// The colorings compared: the seed's greedy, largest valence first, the default, Misra-Gries.
struct Colorings {
    Coloring natural, valence, best, vizing;
};

// Builds the four colorings and prints their table (colors, sizes, tail, build time).
Colorings coloring_table(const ClothModel& m) {
    std::vector<int> ids(m.constraints.size());
    std::iota(ids.begin(), ids.end(), 0);
    Colorings c;
    const auto t0 = std::chrono::steady_clock::now();
    c.natural = greedy_color(m, ids);
    const auto t1 = std::chrono::steady_clock::now();
    c.best = color_constraints(m);
    const auto t2 = std::chrono::steady_clock::now();
    c.vizing = vizing_color(m, ids);
    const auto t3 = std::chrono::steady_clock::now();
    // Largest valence first, as color_constraints tries it internally (shown on its own here).
    std::vector<int> deg(m.positions.size(), 0);
    for (const DistanceConstraint& k : m.constraints) { ++deg[k.a]; ++deg[k.b]; }
    std::vector<int> order = ids;
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        return std::max(deg[m.constraints[x].a], deg[m.constraints[x].b]) >
               std::max(deg[m.constraints[y].a], deg[m.constraints[y].b]);
    });
    const auto t4 = std::chrono::steady_clock::now();
    c.valence = greedy_color(m, order);
    const auto t5 = std::chrono::steady_clock::now();
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    std::printf("| coloring | colors | sizes, largest first | colors < 1%% (constraints) | build ms |\n");
    std::printf("|---|---|---|---|---|\n");
    struct Row { const char* name; const Coloring* c; double ms; };
    const std::string best_name = "default (" + c.best.order + ")";
    for (const Row& row : {Row{"seed greedy (natural)", &c.natural, ms(t0, t1)},
                           Row{"largest valence first", &c.valence, ms(t4, t5)},
                           Row{best_name.c_str(), &c.best, ms(t1, t2)},
                           Row{"misra-gries (vizing_color)", &c.vizing, ms(t2, t3)}}) {
        int tc = 0;
        long long tn = 0;
        tail(*row.c, kDefaultHybridFraction, &tc, &tn);
        const std::string check = check_coloring(m, *row.c);
        std::printf("| %s | %d | %s | %d (%lld) | %.0f |%s\n", row.name, row.c->num_colors, size_summary(*row.c).c_str(),
                    tc, tn, row.ms, check.empty() ? "" : (" INVALID: " + check).c_str());
    }
    std::fflush(stdout);
    return c;
}

// Every mode with every coloring it can use.
void mode_table(const ClothModel& m, const Colorings& c, const Options& o) {
    std::printf("\n| mode | coloring | colored passes | Jacobi constraints | CPU ms/frame | wall ms/frame min / median "
                "| stretch err mean | max | sphere depth |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    const float f = kDefaultHybridFraction;
    print_run("jacobi", "-", run(m, c.best, SolveMode::Jacobi, f, o));
    print_run("seed", "-", run(m, c.best, SolveMode::SeedSplit, f, o));
    for (SolveMode mode : {SolveMode::Coloring, SolveMode::Hybrid}) {
        print_run(to_string(mode), "natural", run(m, c.natural, mode, f, o));
        print_run(to_string(mode), "valence-first", run(m, c.valence, mode, f, o));
        print_run(to_string(mode), "default", run(m, c.best, mode, f, o));
        print_run(to_string(mode), "misra-gries", run(m, c.vizing, mode, f, o));
    }
}

// Hybrid over a range of thresholds, default coloring.
void threshold_sweep(const ClothModel& m, const Coloring& best, const Options& o) {
    std::printf("\nhybrid threshold sweep (default coloring):\n\n");
    std::printf("| --hybrid-fraction | colored passes | Jacobi constraints | CPU ms/frame | wall ms/frame min / median "
                "| stretch err mean | max |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (float fr : {0.0f, 0.005f, 0.01f, 0.02f, 0.05f, 1.0f}) {
        const RunResult r = run(m, best, SolveMode::Hybrid, fr, o);
        if (r.finite)
            std::printf("| %.3f | %d | %d | %.1f | %.1f / %.1f | %.2e | %.2e |\n", fr, r.colored_passes, r.jacobi_size,
                        r.cpu_ms, r.ms_min, r.ms, r.err.mean, r.err.max);
        else
            std::printf("| %.3f | %d | %d | %.1f | %.1f / %.1f | diverged | |\n", fr, r.colored_passes, r.jacobi_size,
                        r.cpu_ms, r.ms_min, r.ms);
        std::fflush(stdout);
    }
}

void study(const std::string& path, const Options& o) {
    std::vector<std::string> warnings;
    Result<ClothModel> loaded = load_obj_cloth(path, MeshOptions{}, &warnings);
    if (!loaded) {
        std::fprintf(stderr, "%s\n", loaded.error().c_str());
        std::exit(2);
    }
    const ClothModel& m = loaded.value();
    std::printf("\n### %s: %d particles, %d stretch + %d bending constraints, max valence %d\n\n", m.name.c_str(),
                m.num_particles(), m.count(ConstraintType::Stretch), m.count(ConstraintType::Bending),
                max_valence(m));
    const Colorings c = coloring_table(m);
    mode_table(m, c, o);
    threshold_sweep(m, c.best, o);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "--frames" || a == "--threads" || a == "--backend") && i + 1 < argc) {
            const std::string v = argv[++i];
            if (a == "--frames") o.frames = std::max(1, std::atoi(v.c_str()));
            else if (a == "--threads") o.threads = std::atoi(v.c_str());
            else o.backend = v;
        } else {
            o.meshes.push_back(a);
        }
    }
    if (o.meshes.empty()) {
        std::fprintf(stderr, "usage: drape_mesh_study [--frames N] [--threads T] [--backend B] mesh.obj...\n");
        return 2;
    }
    std::printf("frames %d, backend %s, threads %d (0 = all)\n", o.frames, o.backend.c_str(), o.threads);
    for (const std::string& p : o.meshes) study(p, o);
    return 0;
}
