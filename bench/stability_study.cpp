// Stability study (not a test): the tables of docs/BENCHMARKS.md (## Stability). For each
// cloth and mode: drape it for --frames frames, or with --jump D drape 30 frames, grab the
// particle nearest the cloth's centre line, move it D metres sideways in one frame, hold it
// for --frames frames and release it for as many. Prints the frame of divergence or the
// stretch error mean / max, the deepest sphere penetration and the lowest particle.
//   drape_stability_study [--frames N] [--jump D] [--backend serial] [--jacobi-scale W]
//                         [--modes jacobi,coloring,hybrid,seed] CLOTH...
// CLOTH is an OBJ file or gridN (N x N cells of 1 cm).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/scene.h"
#include "drape/simulation.h"

namespace {

using namespace drape;

struct Options {
    int frames = 300;
    float jump = 0.0f;
    std::string backend = "serial";
    float jacobi_scale = SimParams{}.jacobi_scale;
    std::vector<SolveMode> modes{SolveMode::Jacobi, SolveMode::Coloring, SolveMode::Hybrid, SolveMode::SeedSplit};
    std::vector<std::string> cloths;
};

Result<ClothModel> load(const std::string& what) {
    if (what.rfind("grid", 0) == 0) {
        GridSpec g;
        g.nx = g.ny = std::atoi(what.c_str() + 4);
        return build_grid(g);
    }
    return load_obj_cloth(what, MeshOptions{});
}

// Frames until the first non-finite one (0: none) over the scenario.
int run_scenario(Simulation& sim, const Options& o) {
    auto advance = [&](int frames, int offset) {
        for (int f = 0; f < frames; ++f)
            if (!sim.step(1).ok()) return offset + f + 1;
        return 0;
    };
    if (o.jump == 0.0f) return advance(o.frames, 0);
    if (int bad = advance(30, 0)) return bad;
    const std::vector<Vec3> x = sim.positions();
    int best = 0;
    for (int k = 0; k < static_cast<int>(x.size()); ++k)
        if (std::fabs(x[k].x) + std::fabs(x[k].z) < std::fabs(x[best].x) + std::fabs(x[best].z)) best = k;
    Ray r{x[best] + Vec3{0.0f, 1.0f, 0.0f}, Vec3{0.0f, -1.0f, 0.0f}};
    if (!sim.grab(r)) return -1;
    r.origin.x += o.jump;
    sim.drag(r);
    if (int bad = advance(o.frames, 30)) return bad;
    sim.release();
    return advance(o.frames, 30 + o.frames);
}

int study(const Options& o) {
    for (const std::string& cloth : o.cloths) {
        Result<ClothModel> m = load(cloth);
        if (!m) {
            std::fprintf(stderr, "%s: %s\n", cloth.c_str(), m.error().c_str());
            return 2;
        }
        const std::string name = cloth.substr(cloth.find_last_of('/') + 1);
        for (SolveMode mode : o.modes) {
            SimParams p;
            p.jacobi_scale = o.jacobi_scale;
            auto sim = Simulation::create(m.value(), p, o.backend, mode);
            if (!sim) {
                std::fprintf(stderr, "%s\n", sim.error().c_str());
                return 2;
            }
            const int bad = run_scenario(*sim.value(), o);
            const std::vector<Vec3> x = sim.value()->positions();
            const StretchError e = stretch_error(sim.value()->model(), x);
            const PositionStats st = position_stats(x, p);
            if (bad < 0)
                std::printf("%-18s %-8s grab missed\n", name.c_str(), to_string(mode));
            else if (bad > 0)
                std::printf("%-18s %-8s non-finite at frame %d\n", name.c_str(), to_string(mode), bad);
            else
                std::printf("%-18s %-8s finite  stretch %.3e / %.3e  depth %.1e  min y %.4f\n", name.c_str(),
                            to_string(mode), e.mean, e.max, st.max_sphere_depth, st.min_y);
            std::fflush(stdout);
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool more = i + 1 < argc;
        if (a == "--frames" && more) o.frames = std::atoi(argv[++i]);
        else if (a == "--jump" && more) o.jump = static_cast<float>(std::atof(argv[++i]));
        else if (a == "--backend" && more) o.backend = argv[++i];
        else if (a == "--jacobi-scale" && more) o.jacobi_scale = static_cast<float>(std::atof(argv[++i]));
        else if (a == "--modes" && more) {
            o.modes.clear();
            std::stringstream list(argv[++i]);
            for (std::string name; std::getline(list, name, ',');) {
                Result<SolveMode> m = parse_mode(name);
                if (!m) {
                    std::fprintf(stderr, "%s\n", m.error().c_str());
                    return 2;
                }
                o.modes.push_back(m.value());
            }
        } else if (!a.empty() && a[0] != '-') o.cloths.push_back(a);
        else {
            std::fprintf(stderr, "usage: drape_stability_study [--frames N] [--jump D] [--backend B] "
                                 "[--jacobi-scale W] [--modes LIST] CLOTH...\n");
            return 2;
        }
    }
    return study(o);
}
