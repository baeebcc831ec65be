// Tiled mode study (not a test): the stretch error after draping per mode and tile size, with
// its distribution, its mean over the second half of the frames (one final state of a draping
// cloth depends on small differences of order: the average over many frames less so), and the
// serial backend's CPU time per frame (this thread's, median), for docs/BENCHMARKS.md ("Tiled
// mode").
//   drape_tiling_study [--frames N] [--tiles 8,16,32] [--shrink S] (--grid N | mesh.obj)...
// --shrink S builds the tiled plan from the rest shape scaled by S (fewer, larger tiles than
// any tile size gives; S small enough: one tile, the tiles' own coloring alone).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "drape/coloring.h"
#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/plan.h"
#include "drape/scene.h"
#include "drape/solver.h"

namespace {

using namespace drape;

struct Options {
    int frames = 120;
    std::vector<int> tiles{16};
    float shrink = 1.0f;
    std::vector<std::string> scenes;
};

std::vector<int> ints(const std::string& s) {
    std::vector<int> out;
    size_t p = 0;
    while (p < s.size()) {
        out.push_back(std::atoi(s.c_str() + p));
        p = s.find(',', p);
        if (p == std::string::npos) break;
        ++p;
    }
    return out;
}

// Per stretch constraint |l - l0| / l0, sorted.
std::vector<double> errors(const ClothModel& m, const std::vector<Vec3>& x) {
    std::vector<double> e;
    for (const DistanceConstraint& c : m.constraints)
        if (c.type == ConstraintType::Stretch && c.rest > 0.0f)
            e.push_back(std::fabs(length(x[c.a] - x[c.b]) - c.rest) / c.rest);
    std::sort(e.begin(), e.end());
    return e;
}

double cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

void run(const ClothModel& m, const PassPlan& plan, const std::string& label, int frames) {
    auto s = create_solver("serial").take();
    s->load(m, plan, SimParams{});
    std::vector<double> ms;  // this thread's CPU time per frame: less hit by other processes than wall time
    std::vector<Vec3> x;
    double late = 0.0;  // sum over the second half's frames of the mean stretch error
    for (int f = 0; f < frames; ++f) {
        const double t0 = cpu_ms();
        s->step(1);
        ms.push_back(cpu_ms() - t0);
        if (2 * f < frames) continue;
        s->get_positions(x);
        const std::vector<double> ef = errors(m, x);
        double sum = 0.0;
        for (double v : ef) sum += v;
        late += ef.empty() ? 0.0 : sum / static_cast<double>(ef.size());
    }
    late /= static_cast<double>(frames - (frames + 1) / 2);
    std::sort(ms.begin(), ms.end());
    s->get_positions(x);
    const std::vector<double> e = errors(m, x);
    if (std::getenv("STUDY_WORST")) {  // the worst stretch constraints: where they are
        std::vector<std::pair<double, int>> worst;
        for (int k = 0; k < m.num_constraints(); ++k) {
            const DistanceConstraint& c = m.constraints[k];
            if (c.type == ConstraintType::Stretch)
                worst.push_back({std::fabs(length(x[c.a] - x[c.b]) - c.rest) / c.rest, k});
        }
        std::sort(worst.rbegin(), worst.rend());
        for (int i = 0; i < 5 && i < static_cast<int>(worst.size()); ++i) {
            const DistanceConstraint& c = m.constraints[worst[i].second];
            std::printf("  worst %.4f: particles %d %d at (%.3f %.3f %.3f)\n", worst[i].first, c.a, c.b, x[c.a].x,
                        x[c.a].y, x[c.a].z);
        }
    }
    double mean = 0.0;
    for (double v : e) mean += v;
    mean /= e.empty() ? 1.0 : static_cast<double>(e.size());
    auto q = [&](double f) { return e.empty() ? 0.0 : e[static_cast<size_t>(f * (e.size() - 1))]; };
    std::printf("| %s | %s | %zu | %.5f | %.5f | %.5f | %.5f | %.5f | %.4f | %.2f |\n", m.name.c_str(),
                label.c_str(), plan.passes.size(), late, mean, q(0.5), q(0.9), q(0.99), e.empty() ? 0.0 : e.back(),
                ms.empty() ? 0.0 : ms[ms.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--frames" && i + 1 < argc) o.frames = std::atoi(argv[++i]);
        else if (a == "--tiles" && i + 1 < argc) o.tiles = ints(argv[++i]);
        else if (a == "--shrink" && i + 1 < argc) o.shrink = static_cast<float>(std::atof(argv[++i]));
        else if (a == "--grid" && i + 1 < argc) o.scenes.push_back("grid:" + std::string(argv[++i]));
        else o.scenes.push_back(a);
    }
    std::printf("| cloth | mode | passes | mean, 2nd half | mean | p50 | p90 | p99 | max | serial CPU ms/frame (median) |\n"
                "|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& sc : o.scenes) {
        ClothModel m;
        if (sc.rfind("grid:", 0) == 0) {
            GridSpec g;
            g.nx = g.ny = std::atoi(sc.c_str() + 5);
            m = build_grid(g).take();
        } else {
            Result<ClothModel> r = load_obj_cloth(sc, MeshOptions{}, nullptr);
            if (!r.ok()) {
                std::fprintf(stderr, "%s\n", r.error().c_str());
                return 2;
            }
            m = r.take();
        }
        const Coloring c = color_constraints(m);
        run(m, make_plan(m, c, SolveMode::Coloring, 0.0f), "coloring", o.frames);
        // The tiles' coloring over the whole cloth: first-fit per type in index order.
        Coloring ff;
        ff.color.assign(m.constraints.size(), -1);
        for (ConstraintType type : {ConstraintType::Bending, ConstraintType::Shear, ConstraintType::Stretch}) {
            std::vector<int> ids;
            for (int k = 0; k < m.num_constraints(); ++k)
                if (m.constraints[k].type == type) ids.push_back(k);
            const Coloring g = greedy_color(m, ids);
            for (int k : ids) ff.color[k] = g.color[k] + ff.num_colors;
            ff.num_colors += g.num_colors;
        }
        run(m, make_plan(m, ff, SolveMode::Coloring, 0.0f), "coloring first-fit per type", o.frames);
        ClothModel shrunk = m;
        for (Vec3& x : shrunk.positions) x = x * o.shrink;
        for (int t : o.tiles) {
            const PassPlan p = make_plan(shrunk, c, SolveMode::Tiled, 0.0f, t);
            run(m, p, "tiled " + std::to_string(t) + (o.shrink != 1.0f ? " shrink" : ""), o.frames);
        }
    }
    return 0;
}
