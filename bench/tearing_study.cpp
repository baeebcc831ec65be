// What tearing costs (docs/BENCHMARKS.md, "Tearing"): the scan every frame pays (the strain of
// every stretch constraint, nothing torn) and a tear event (the split, the coloring, the plan
// and the solver's reload). A grid of N x N cells of 1/N m hangs from two corners with
// --tear 0.1 until its corners tear; then the first tear is applied and timed.
//   drape_tearing_study [N ...] [--backend B] [--mode M]    (default: 100 200, omp, hybrid)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "drape/cloth_spec.h"
#include "drape/simulation.h"
#include "tearing.h"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

int study(int n, const std::string& backend, drape::SolveMode mode) {
    using namespace drape;
    GridSpec g;
    g.nx = g.ny = n;
    g.spacing = 1.0f / static_cast<float>(n);
    Result<ClothModel> built = build_grid(g);
    if (!built) return std::fprintf(stderr, "%s\n", built.error().c_str()), 2;
    ClothModel cloth = built.take();
    apply_pins(cloth, Pins::TopCorners);
    SimParams p;
    p.sphere = false;
    p.ground = false;
    p.tear_strain = 0.1f;
    auto made = Simulation::create(cloth, p, backend, mode);
    if (!made) return std::fprintf(stderr, "%s\n", made.error().c_str()), 2;
    auto sim = made.take();

    // The scan alone, on the resting start (no candidate), best of 20.
    const std::vector<Vec3> x = sim->positions();
    double scan = 1e30;
    for (int i = 0; i < 20; ++i) {
        const auto t0 = Clock::now();
        const TearResult none = tear_cloth(sim->model(), x, p.tear_strain);
        scan = std::min(scan, ms_since(t0));
        if (none.splits != 0) return std::fprintf(stderr, "the rest state tore\n"), 1;
    }
    double frame = 0.0;
    int frames = 0;
    while (!sim->tear_pending() && frames < 600) {
        const auto t0 = Clock::now();
        if (!sim->step(1).ok()) return std::fprintf(stderr, "non-finite\n"), 1;
        frame += ms_since(t0);
        ++frames;
    }
    if (!sim->tear_pending()) return std::fprintf(stderr, "no tear in 600 frames\n"), 1;
    const int before = sim->model().num_particles();
    auto t0 = Clock::now();  // the split again, as the frame's end found it
    const TearResult again = tear_cloth(sim->model(), sim->positions(), p.tear_strain);
    const double split = ms_since(t0);
    t0 = Clock::now();
    if (!sim->apply_tear().ok()) return 1;
    const double event = ms_since(t0);
    // Its parts, again on the torn cloth: the coloring, the plan, the solver's load.
    t0 = Clock::now();
    const Coloring coloring = color_constraints(sim->model());
    const double color_ms = ms_since(t0);
    t0 = Clock::now();
    const PassPlan plan = make_plan(sim->model(), coloring, mode, sim->hybrid_fraction(), sim->tile_size());
    const double plan_ms = ms_since(t0);
    t0 = Clock::now();
    sim->solver().load(sim->model(), plan, sim->params());
    const double load_ms = ms_since(t0);
    std::printf("grid %dx%d (%d particles, %d constraints), %s %s, frame %d: scan %.3f ms a frame, a frame "
                "%.2f ms (mean before the tear); tear of %d particles: split %.2f ms + rebuild %.2f ms "
                "(coloring %.2f, plan %.2f, load %.2f)\n",
                n, n, before, sim->model().num_constraints(), backend.c_str(), to_string(mode), frames, scan,
                frame / frames, again.splits, split, event, color_ms, plan_ms, load_ms);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<int> sizes;
    std::string backend = "omp", mode_name = "hybrid";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--backend" && i + 1 < argc) backend = argv[++i];
        else if (a == "--mode" && i + 1 < argc) mode_name = argv[++i];
        else sizes.push_back(std::atoi(a.c_str()));
    }
    if (sizes.empty()) sizes = {100, 200};
    auto mode = drape::parse_mode(mode_name);
    if (!mode) return std::fprintf(stderr, "%s\n", mode.error().c_str()), 2;
    for (int n : sizes)
        if (int rc = study(n, backend, mode.value())) return rc;
    return 0;
}
