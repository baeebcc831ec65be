// What tearing costs (docs/BENCHMARKS.md, "Tearing"): the scan every frame pays (the strain of
// every stretch constraint, nothing torn) and a tear event (the split, the coloring, the plan
// and the solver's reload). A grid of N x N cells of 1/N m hangs from two corners with
// --tear 0.1 until its corners tear; then its first tear events are timed, each against a frame.
//   drape_tearing_study [N ...] [--backend B] [--mode M] [--no-tethers]
//   (default: 100 200, omp, hybrid, tethers on as SimParams has them)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "drape/cloth_spec.h"
#include "drape/simulation.h"
#include "common/tethers.h"
#include "tearing.h"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

int study(int n, const std::string& backend, drape::SolveMode mode, bool tethers) {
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
    p.tethers = tethers;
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
    // Until kEvents tear events are timed: each one's split again (as the frame's end found
    // it), the event (Simulation::apply_tear) and the frame after it (what the event leaves to
    // the next step: tethers fitted to the new cloth, new arrays touched), against the mean of
    // the plain frames (after the first two, the team's start; neither after an event nor
    // ending in a split).
    constexpr int kEvents = 5;
    std::vector<double> split, event, after, anew_ms, repaired;
    double plain = 0.0;
    int frames = 0, counted = 0, splits = 0, first = -1, before = 0;
    while (static_cast<int>(event.size()) < kEvents && frames < 600) {
        bool torn = false;
        if (sim->tear_pending()) {
            if (first < 0) first = frames, before = sim->model().num_particles();
            auto t0 = Clock::now();
            const TearResult again = tear_cloth(sim->model(), sim->positions(), p.tear_strain);
            split.push_back(ms_since(t0));
            splits += again.splits;
            // The tethers of the torn cloth built anew (what the reload did before the repair)
            // and repaired from the old cloth's (what it does now).
            const std::vector<float> w = sim->solver().get_state().inv_mass;
            const Tethers old = build_tethers(sim->model().num_particles(), sim->model().constraints, w);
            const std::vector<float> torn_w = carry_inverse_masses(w, again);
            t0 = Clock::now();
            const Tethers anew = build_tethers(again.model.num_particles(), again.model.constraints, torn_w);
            anew_ms.push_back(ms_since(t0));
            t0 = Clock::now();
            const Tethers fixed = repair_tethers(old, again.source, again.changed, again.model.constraints, torn_w);
            repaired.push_back(ms_since(t0));
            if (fixed.from != anew.from || fixed.dist != anew.dist) return std::fprintf(stderr, "repair differs\n"), 1;
            t0 = Clock::now();
            if (!sim->apply_tear().ok()) return 1;
            event.push_back(ms_since(t0));
            torn = true;
        }
        const auto t0 = Clock::now();
        if (!sim->step(1).ok()) return std::fprintf(stderr, "non-finite\n"), 1;
        const double ms = ms_since(t0);
        if (torn) after.push_back(ms);
        else if (++frames > 2 && !sim->tear_pending()) plain += ms, ++counted;
    }
    if (event.empty() || counted == 0) return std::fprintf(stderr, "no tear in 600 frames\n"), 1;
    const double frame = plain / counted;
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    std::printf("grid %dx%d (%d particles), %s %s, first tear at frame %d: scan %.3f ms a frame, a frame %.2f ms "
                "(mean of %d plain ones); %zu tear events (%d particles split), median: split %.2f ms "
                "(%.3f frame), event %.2f ms (%.3f frame), the frame after %.2f ms (%.3f frame); tethers built anew "
                "%.2f ms (%.3f frame), repaired %.2f ms (%.3f frame)\n",
                n, n, before, backend.c_str(), to_string(mode), first, scan, frame, counted, event.size(), splits,
                median(split), median(split) / frame, median(event), median(event) / frame, median(after),
                median(after) / frame, median(anew_ms), median(anew_ms) / frame, median(repaired), median(repaired) / frame);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<int> sizes;
    std::string backend = "omp", mode_name = "hybrid";
    bool tethers = true;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--backend" && i + 1 < argc) backend = argv[++i];
        else if (a == "--mode" && i + 1 < argc) mode_name = argv[++i];
        else if (a == "--no-tethers") tethers = false;
        else sizes.push_back(std::atoi(a.c_str()));
    }
    if (sizes.empty()) sizes = {100, 200};
    auto mode = drape::parse_mode(mode_name);
    if (!mode) return std::fprintf(stderr, "%s\n", mode.error().c_str()), 2;
    for (int n : sizes)
        if (int rc = study(n, backend, mode.value(), tethers)) return rc;
    return 0;
}
