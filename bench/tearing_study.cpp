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
#include <memory>
#include <string>
#include <vector>

#include "drape/cloth_spec.h"
#include "drape/simulation.h"
#include "common/tethers.h"
#include "tearing.h"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::unique_ptr<drape::Simulation> hanging(int n, const std::string& backend, drape::SolveMode mode, bool tethers) {
    using namespace drape;
    GridSpec g;
    g.nx = g.ny = n;
    g.spacing = 1.0f / static_cast<float>(n);
    Result<ClothModel> grid = build_grid(g);
    if (!grid) return std::fprintf(stderr, "%s\n", grid.error().c_str()), nullptr;
    ClothModel cloth = grid.take();
    apply_pins(cloth, Pins::TopCorners);
    SimParams p;
    p.sphere = false;
    p.ground = false;
    p.tear_strain = 0.1f;
    p.tethers = tethers;
    auto made = Simulation::create(cloth, p, backend, mode);
    if (!made) return std::fprintf(stderr, "%s\n", made.error().c_str()), nullptr;
    return made.take();
}

// Per tear event (ms): the split again (as the frame's end found it), the event
// (Simulation::apply_tear), the frame after it (what the event leaves to the next step; where
// that frame's end found the next tear, less that split, timed again as the next event's is), and
// the torn cloth's tethers built anew (what the reload did before the repair) and repaired
// from the old cloth's (what it does now).
struct EventTimes {
    std::vector<double> split, event, after, built, repaired;
    int splits = 0;
};

// Times the pending tear event; false where the repair differs from a build or a step fails.
bool time_event(drape::Simulation& sim, EventTimes& t) {
    using namespace drape;
    auto t0 = Clock::now();
    const TearResult again = tear_cloth(sim.model(), sim.positions(), sim.params().tear_strain);
    t.split.push_back(ms_since(t0));
    t.splits += again.splits;
    const std::vector<float> w = sim.solver().get_state().inv_mass;
    const Tethers old = build_tethers(sim.model().num_particles(), sim.model().constraints, w);
    const std::vector<float> torn_w = carry_inverse_masses(w, again);
    t0 = Clock::now();
    const Tethers anew = build_tethers(again.model.num_particles(), again.model.constraints, torn_w);
    t.built.push_back(ms_since(t0));
    Tethers spare = old;  // the repair patches the old graph in place, as the solver's does
    t0 = Clock::now();
    const Tethers fixed = repair_tethers(std::move(spare), again.source, again.changed, again.model.constraints, torn_w);
    t.repaired.push_back(ms_since(t0));
    if (fixed.from != anew.from || fixed.dist != anew.dist) return std::fprintf(stderr, "repair differs\n"), false;
    t0 = Clock::now();
    if (!sim.apply_tear().ok()) return false;
    t.event.push_back(ms_since(t0));
    t0 = Clock::now();
    if (!sim.step(1).ok()) return std::fprintf(stderr, "non-finite\n"), false;
    double after = ms_since(t0);
    if (sim.tear_pending()) {  // the step's end split the next tear: not the event's to pay
        t0 = Clock::now();
        const TearResult next = tear_cloth(sim.model(), sim.positions(), sim.params().tear_strain);
        after -= ms_since(t0);
        if (next.splits == 0) return std::fprintf(stderr, "the pending tear did not split again\n"), false;
    }
    t.after.push_back(after);
    return true;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

int study(int n, const std::string& backend, drape::SolveMode mode, bool tethers) {
    using namespace drape;
    auto sim = hanging(n, backend, mode, tethers);
    if (!sim) return 2;
    // The scan alone, on the resting start (no candidate), best of 20.
    const std::vector<Vec3> x = sim->positions();
    double scan = 1e30;
    for (int i = 0; i < 20; ++i) {
        const auto t0 = Clock::now();
        const TearResult none = tear_cloth(sim->model(), x, sim->params().tear_strain);
        scan = std::min(scan, ms_since(t0));
        if (none.splits != 0) return std::fprintf(stderr, "the rest state tore\n"), 1;
    }
    // Until kEvents tear events are timed, against the mean of the plain frames (after the
    // first two, the team's start; neither after an event nor ending in a split).
    constexpr int kEvents = 5;
    EventTimes t;
    double plain = 0.0;
    int frames = 0, counted = 0, first = -1, before = 0;
    while (static_cast<int>(t.event.size()) < kEvents && frames < 600) {
        ++frames;
        if (sim->tear_pending()) {
            if (first < 0) first = frames, before = sim->model().num_particles();
            if (!time_event(*sim, t)) return 1;
            continue;
        }
        const auto t0 = Clock::now();
        if (!sim->step(1).ok()) return std::fprintf(stderr, "non-finite\n"), 1;
        if (frames > 2 && !sim->tear_pending()) plain += ms_since(t0), ++counted;
    }
    if (t.event.empty() || counted == 0) return std::fprintf(stderr, "no tear in 600 frames\n"), 1;
    const double f = plain / counted;
    std::printf("grid %dx%d (%d particles), %s %s, first tear at frame %d: scan %.3f ms a frame, a frame %.2f ms "
                "(mean of %d plain ones); %zu tear events (%d particles split), median: split %.2f ms "
                "(%.3f frame), event %.2f ms (%.3f frame), the frame after %.2f ms (%.3f frame); tethers built anew "
                "%.2f ms (%.3f frame), repaired %.2f ms (%.3f frame)\n",
                n, n, before, backend.c_str(), to_string(mode), first, scan, f, counted, t.event.size(), t.splits,
                median(t.split), median(t.split) / f, median(t.event), median(t.event) / f, median(t.after),
                median(t.after) / f, median(t.built), median(t.built) / f, median(t.repaired), median(t.repaired) / f);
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
