// drape_collision_study: the measurements behind docs/BENCHMARKS.md (## Self-collision).
// Not a test. Prints one JSON object per line.
//
//   drape_collision_study penetration [--frames 300] [--grid 40] [--backend omp]
//       interpenetration (pairs closer than one radius) after settling, self-collision off vs on,
//       for the pile, two-cloth and sphere scenes; rebuilds and the collision stage's time
//   drape_collision_study cost [--grids 50,100,200,400] [--reps 20] [--threads 0]
//       cost of one substep's hash build + list query and of the contact solve alone, on a
//       settled pile, serial and omp
//   drape_collision_study sdf [--cells 32,64,128] [--queries 200000] [--exact-winding 1]
//       mesh collider: SDF build time and memory, SDF query vs exact (BVH) query per point;
//       with --exact-winding 1 also the build with the exact winding-number sum (build_exact_ms)
//       and whether it gives the same SDF
#include <omp.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "collision_scenes.h"
#include "common/host_contacts.h"
#include "drape/collider_io.h"
#include "drape/collision.h"
#include "drape/metrics.h"
#include "drape/simulation.h"

namespace {

using namespace drape;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// CPU time of the calling thread (ms): on a shared machine, what the work cost while it ran.
double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

std::vector<int> ints(const std::string& s) {
    std::vector<int> out;
    std::stringstream ss(s);
    std::string t;
    while (std::getline(ss, t, ',')) out.push_back(std::atoi(t.c_str()));
    return out;
}

struct Scene {
    std::string name;
    ClothModel model;
    SimParams params;
};

std::vector<Scene> scenes(int n) {
    std::vector<Scene> out;
    SimParams ground;
    ground.sphere = false;
    out.push_back({"pile", scenes::standing_cloth(n, 1.0f / static_cast<float>(n), 0.05f), scenes::pile_params(false)});
    out.push_back({"two_cloths", scenes::two_cloths(n, 1.0f / static_cast<float>(n), 0.3f, 0.6f), ground});
    out.push_back({"sphere", scenes::sphere_drape(n, 3.0f), scenes::sphere_params(false)});
    return out;
}

int penetration(int frames, int n, const std::string& backend) {
    for (const Scene& sc : scenes(n)) {
        for (bool on : {false, true}) {
            SimParams p = sc.params;
            p.self_collision = on;
            auto r = Simulation::create(sc.model, p, backend, SolveMode::Hybrid);
            if (!r.ok()) { std::fprintf(stderr, "%s\n", r.error().c_str()); return 2; }
            Simulation& sim = *r.value();
            double collision_ms = 0.0, total_ms = 0.0;
            const double cpu0 = thread_cpu_ms();
            for (int f = 0; f < frames; ++f) {
                const Status st = sim.step(1);
                if (!st.ok()) { std::fprintf(stderr, "%s\n", st.error.c_str()); return 1; }
                collision_ms += sim.solver().stage_times().ms[static_cast<int>(Stage::Collision)];
                total_ms += sim.solver().stage_times().total_ms;
            }
            const double cpu_ms = (thread_cpu_ms() - cpu0) / frames;
            const std::vector<Vec3> x = sim.positions();
            const float radius = effective_collision_radius(sim.model(), p.collision_radius);
            const long long within_r = count_close_pairs(sim.model(), x, radius, radius);
            const long long within_d = count_close_pairs(sim.model(), x, radius, 2.0f * radius * 0.9f);
            const StretchError se = stretch_error(sim.model(), x);
            const PositionStats ps = position_stats(x, p);
            std::printf("{\"study\":\"penetration\",\"scene\":\"%s\",\"particles\":%d,\"frames\":%d,\"backend\":\"%s\","
                        "\"self_collision\":%s,\"radius\":%g,\"pairs_closer_than_r\":%lld,"
                        "\"pairs_closer_than_0.9D\":%lld,\"stretch_mean\":%.4g,\"mean_y\":%.4f,\"ms_per_frame\":%.3f,"
                        "\"collision_ms_per_frame\":%.3f,\"serial_cpu_ms_per_frame\":%.3f}\n",
                        sc.name.c_str(), sim.model().num_particles(), frames, backend.c_str(), on ? "true" : "false",
                        static_cast<double>(radius), within_r, within_d, se.mean, ps.mean_y, total_ms / frames,
                        collision_ms / frames, backend == "serial" ? cpu_ms : 0.0);
            std::fflush(stdout);
        }
    }
    return 0;
}

// Times HostContacts on a settled pile: forced rebuild + solve against solve alone.
int cost(const std::vector<int>& grids, int reps, int threads) {
    for (int n : grids) {
        const SimParams p = scenes::pile_params(true);
        auto r = Simulation::create(scenes::standing_cloth(n, 1.0f / static_cast<float>(n), 0.05f), p, "omp",
                                    SolveMode::Hybrid);
        if (!r.ok()) { std::fprintf(stderr, "%s\n", r.error().c_str()); return 2; }
        r.value()->step(120);
        const ParticleState st = r.value()->solver().get_state();
        HostContacts c;
        c.load(r.value()->model(), p);
        for (const char* backend : {"serial", "omp"}) {
            const bool par = std::string(backend) == "omp";
            const int t = par ? (threads > 0 ? threads : omp_get_max_threads()) : 1;
            std::vector<Vec3> x = st.x;
            const std::vector<Vec3> prev = st.x;
            const int np = static_cast<int>(x.size());
            // Median wall time per call; serial also the thread's CPU time (robust to a busy machine).
            auto run = [&](bool rebuild, double* cpu) {
                std::vector<double> samples, cpus;
                for (int k = 0; k < reps; ++k) {
                    x = st.x;
                    if (rebuild) c.invalidate();
                    const auto t0 = Clock::now();
                    const double c0 = thread_cpu_ms();
                    if (par) {
#pragma omp parallel num_threads(t)
                        c.apply(x.data(), prev.data(), st.inv_mass.data(), np);
                    } else {
                        c.apply(x.data(), prev.data(), st.inv_mass.data(), np);
                    }
                    cpus.push_back(thread_cpu_ms() - c0);
                    samples.push_back(ms_since(t0));
                }
                std::sort(samples.begin(), samples.end());
                std::sort(cpus.begin(), cpus.end());
                *cpu = cpus[cpus.size() / 2];
                return samples[samples.size() / 2];
            };
            double cpu_build = 0.0, cpu_solve = 0.0;
            run(true, &cpu_build);  // warm-up, and lists for the solve-only runs
            const double with_build = run(true, &cpu_build);
            const double solve_only = run(false, &cpu_solve);
            const SelfCollisionStats s = c.stats();
            std::printf("{\"study\":\"cost\",\"particles\":%d,\"backend\":\"%s\",\"threads\":%d,"
                        "\"build_query_ms\":%.4f,\"solve_ms\":%.4f,\"rebuild_substep_ms\":%.4f,"
                        "\"listed_per_particle\":%.2f,\"overflows\":%lld%s}\n",
                        np, backend, t, with_build - solve_only, solve_only, with_build,
                        static_cast<double>(s.listed) / np, s.overflows,
                        par ? "" : (",\"cpu_build_query_ms\":" + std::to_string(cpu_build - cpu_solve) +
                                    ",\"cpu_solve_ms\":" + std::to_string(cpu_solve)).c_str());
            std::fflush(stdout);
        }
    }
    return 0;
}

struct QueryTimes {
    double sdf_ns = 0.0, exact_ns = 0.0;  // per query
    double err = 0.0;                     // largest |sdf - exact| (m)
    double sink = 0.0;                    // keeps the loops
};

// The SDF's and the exact distance's query times at `queries` random points of the mesh's box.
QueryTimes time_queries(const ColliderMesh& mesh, int queries) {
    auto shared = std::make_shared<const ColliderMesh>(mesh);
    const Collider col = mesh_collider(shared);
    const MeshDistance exact(mesh);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> ux(mesh.min.x, mesh.max.x), uy(mesh.min.y, mesh.max.y),
        uz(mesh.min.z, mesh.max.z);
    std::vector<Vec3> pts(queries);
    for (Vec3& p : pts) p = Vec3{ux(rng), uy(rng), uz(rng)};
    const ColliderSet set = make_collider_set({col});
    QueryTimes q;
    auto t2 = Clock::now();
    std::vector<float> approx(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        Vec3 nrm;
        approx[i] = collider_eval(set.items[0], set.sdf.data(), pts[i], &nrm);
        q.sink += approx[i];
    }
    q.sdf_ns = ms_since(t2) * 1e6 / queries;
    t2 = Clock::now();
    for (size_t i = 0; i < pts.size(); ++i) {
        const float e = exact.signed_distance(pts[i]);
        q.err = std::max(q.err, static_cast<double>(std::fabs(e - approx[i])));
        q.sink += e;
    }
    q.exact_ns = ms_since(t2) * 1e6 / queries;
    return q;
}

int sdf(const std::string& path, const std::vector<int>& cells, int queries, bool exact_winding) {
    for (int k : cells) {
        ColliderMeshOptions o;
        const auto t0 = Clock::now();
        Result<PolygonMesh> poly = read_obj(path);
        if (!poly.ok()) { std::fprintf(stderr, "%s\n", poly.error().c_str()); return 2; }
        Result<ColliderMesh> probe = build_collider_mesh(poly.value().vertices, poly.value().faces, o);
        if (!probe.ok()) { std::fprintf(stderr, "%s\n", probe.error().c_str()); return 2; }
        const Vec3 ext = probe.value().max - probe.value().min;
        o.cell = std::max(ext.x, std::max(ext.y, ext.z)) / static_cast<float>(k);
        const auto t1 = Clock::now();
        const double c1 = thread_cpu_ms();  // the build's CPU time, with OMP_NUM_THREADS=1
        Result<ColliderMesh> m = build_collider_mesh(poly.value().vertices, poly.value().faces, o);
        const double build_ms = ms_since(t1), build_cpu_ms = thread_cpu_ms() - c1;
        (void)t0;
        if (!m.ok()) { std::fprintf(stderr, "%s\n", m.error().c_str()); return 2; }
        double build_exact_ms = -1.0, build_exact_cpu_ms = -1.0;
        bool same = true;
        if (exact_winding) {
            ColliderMeshOptions e = o;
            e.exact_winding = true;
            const auto t3 = Clock::now();
            const double c3 = thread_cpu_ms();
            Result<ColliderMesh> x = build_collider_mesh(poly.value().vertices, poly.value().faces, e);
            build_exact_ms = ms_since(t3);
            build_exact_cpu_ms = thread_cpu_ms() - c3;
            same = x.ok() && x.value().sdf.values == m.value().sdf.values;
        }
        const ColliderMesh& mesh = m.value();
        const QueryTimes q = time_queries(mesh, queries);
        std::printf("{\"study\":\"sdf\",\"mesh\":\"%s\",\"triangles\":%zu,\"cells_across\":%d,\"nodes\":\"%dx%dx%d\","
                    "\"mib\":%.2f,\"build_ms\":%.1f,\"sdf_query_ns\":%.1f,\"exact_query_ns\":%.1f,"
                    "\"max_abs_error_m\":%.5f,\"cell_m\":%.5f,\"build_exact_ms\":%.1f,"
                    "\"build_cpu_ms\":%.1f,\"build_exact_cpu_ms\":%.1f,\"exact_same_sdf\":%s,\"sink\":%.1f}\n",
                    path.c_str(), mesh.triangles.size(), k, mesh.sdf.nx, mesh.sdf.ny, mesh.sdf.nz,
                    mesh.sdf.bytes() / 1048576.0, build_ms, q.sdf_ns, q.exact_ns, q.err,
                    static_cast<double>(mesh.sdf.cell), build_exact_ms, build_cpu_ms,
                    build_exact_cpu_ms, same ? "true" : "false", q.sink);
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: drape_collision_study penetration|cost|sdf [options]\n");
        return 2;
    }
    const std::string what = argv[1];
    int frames = 300, grid = 40, reps = 20, threads = 0, queries = 200000, exact_winding = 0;
    std::string backend = "omp", mesh = "assets/colliders/table.obj";
    std::vector<int> grids{50, 100, 200, 400}, cells{32, 64, 128};
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string a = argv[i], v = argv[i + 1];
        if (a == "--frames") frames = std::atoi(v.c_str());
        else if (a == "--grid") grid = std::atoi(v.c_str());
        else if (a == "--backend") backend = v;
        else if (a == "--grids") grids = ints(v);
        else if (a == "--reps") reps = std::atoi(v.c_str());
        else if (a == "--threads") threads = std::atoi(v.c_str());
        else if (a == "--mesh") mesh = v;
        else if (a == "--cells") cells = ints(v);
        else if (a == "--queries") queries = std::atoi(v.c_str());
        else if (a == "--exact-winding") exact_winding = std::atoi(v.c_str());
        else { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return 2; }
    }
    if (what == "penetration") return penetration(frames, grid, backend);
    if (what == "cost") return cost(grids, std::max(1, reps), threads);
    if (what == "sdf") return sdf(mesh, cells, std::max(1, queries), exact_winding != 0);
    std::fprintf(stderr, "unknown study '%s'\n", what.c_str());
    return 2;
}
