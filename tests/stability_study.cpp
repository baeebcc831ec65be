// PROTOTYPE study of Jacobi update rules (not committed in this form).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/constraint_math.h"
#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/scene.h"
#include "drape/simulation.h"

using namespace drape;

static ClothModel load(const std::string& what) {
    if (what.rfind("grid", 0) == 0) {
        GridSpec g;
        g.nx = g.ny = std::atoi(what.c_str() + 4);
        return build_grid(g).take();
    }
    auto r = load_obj_cloth(what, MeshOptions{});
    if (!r) { std::fprintf(stderr, "%s\n", r.error().c_str()); std::exit(2); }
    return r.take();
}

int main(int argc, char** argv) {
    // study VARIANT OMEGA GUARD SCENARIO FRAMES JUMP mode mesh...
    if (argc < 9) return 2;
    g_proto_variant = std::atoi(argv[1]);
    const float omega = std::atof(argv[2]);
    g_proto_guard = std::atof(argv[3]);
    const std::string scenario = argv[4];
    const int frames = std::atoi(argv[5]);
    const float jump = std::atof(argv[6]);
    SolveMode mode = parse_mode(argv[7]).value();
    for (int i = 8; i < argc; ++i) {
        ClothModel m = load(argv[i]);
        SimParams p;
        p.jacobi_scale = omega;
        auto sr = Simulation::create(m, p, "serial", mode);
        if (!sr) { std::fprintf(stderr, "%s\n", sr.error().c_str()); return 2; }
        auto sim = sr.take();
        int bad = -1;
        std::string name = argv[i];
        name = name.substr(name.find_last_of('/') + 1);
        if (scenario == "drape") {
            for (int f = 0; f < frames && bad < 0; ++f)
                if (!sim->step(1).ok()) bad = f + 1;
        } else {  // jump: drape 30, grab the particle nearest the centre top, move it sideways by `jump`
            for (int f = 0; f < 30 && bad < 0; ++f)
                if (!sim->step(1).ok()) bad = f + 1;
            std::vector<Vec3> x = sim->positions();
            int best = 0;
            for (int k = 0; k < (int)x.size(); ++k)
                if (std::fabs(x[k].x) + std::fabs(x[k].z) < std::fabs(x[best].x) + std::fabs(x[best].z)) best = k;
            Ray r{x[best] + Vec3{0, 1, 0}, Vec3{0, -1, 0}};
            if (!sim->grab(r)) { std::printf("%s: grab missed\n", name.c_str()); continue; }
            r.origin.x += jump;
            sim->drag(r);
            for (int f = 0; f < frames && bad < 0; ++f)
                if (!sim->step(1).ok()) bad = 30 + f + 1;
            sim->release();
            for (int f = 0; f < frames && bad < 0; ++f)
                if (!sim->step(1).ok()) bad = 30 + frames + f + 1;
        }
        std::vector<Vec3> x = sim->positions();
        StretchError e = stretch_error(sim->model(), x);
        PositionStats st = position_stats(x, sim->params());
        if (bad >= 0)
            std::printf("%-18s %-8s v%d w%.2f g%.0e  NaN at frame %d\n", name.c_str(), argv[7], g_proto_variant, omega,
                        g_proto_guard, bad);
        else
            std::printf("%-18s %-8s v%d w%.2f g%.0e  ok  err %.3e / %.3e  depth %.2e miny %.4f\n", name.c_str(), argv[7],
                        g_proto_variant, omega, g_proto_guard, e.mean, e.max, st.max_sphere_depth, st.min_y);
    }
    return 0;
}
