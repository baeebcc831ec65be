// OpenMP backend. One parallel region per step() call (entering a region costs microseconds,
// which at 30 substeps x ~14 stages would dominate small cloths); every stage is an `omp for`
// with static scheduling and its implicit barrier. Results are bitwise equal to the serial
// backend for any thread count: independent passes write disjoint particles, Jacobi passes and
// normals gather per particle in the fixed ascending order the serial scatter adds in.
#include "omp/omp_solver.h"

#include <omp.h>

#include <chrono>

#include "common/cpu_info.h"
#include "common/host_cloth.h"

namespace drape {
namespace {

class OmpSolver final : public HostSolver {
public:
    explicit OmpSolver(int threads) : threads_(threads > 0 ? threads : omp_get_max_threads()) {}

    BackendInfo info() const override { return BackendInfo{"omp", cpu_model_name(), threads_}; }

    void step(int frames) override {
        times_ = StageTimes{};
        const auto start = std::chrono::steady_clock::now();
        const int n = cloth_.n();
        const int substeps = cloth_.params.substeps;
        const SubstepConsts& k = cloth_.consts;
        Vec3* x = cloth_.x.data();
        Vec3* v = cloth_.v.data();
        Vec3* prev = cloth_.prev.data();
        const float* w = cloth_.w.data();
        const DistanceConstraint* cons = cloth_.plan.constraints.data();
        Vec3* g = cloth_.g.data();
        const std::vector<Pass>& passes = cloth_.plan.passes;
        const int num_tris = static_cast<int>(cloth_.triangles.size());
        StageClock clock;

#pragma omp parallel num_threads(threads_)
        {
            const bool master = omp_get_thread_num() == 0;
            for (int f = 0; f < frames; ++f) {
                for (int s = 0; s < substeps; ++s) {
#pragma omp for schedule(static)
                    for (int i = 0; i < n; ++i) integrate_particle(k, w[i], x[i], v[i], prev[i]);
                    if (master) clock.mark(times_, Stage::Integrate);

                    for (const Pass& pass : passes) {
                        if (pass.independent) {
#pragma omp for schedule(static)
                            for (int c = pass.begin; c < pass.end; ++c) {
                                const DistanceConstraint con = cons[c];
                                const float wa = w[con.a], wb = w[con.b];
                                const Vec3 gc = distance_correction(x[con.a], x[con.b], wa, wb, con.rest,
                                                                    k.alpha[static_cast<int>(con.type)]);
                                x[con.a] += wa * gc;
                                x[con.b] -= wb * gc;
                            }
                            if (master) clock.mark(times_, Stage::SolveColored);
                        } else {
#pragma omp for schedule(static)
                            for (int c = pass.begin; c < pass.end; ++c) {
                                const DistanceConstraint con = cons[c];
                                g[c] = distance_correction(x[con.a], x[con.b], w[con.a], w[con.b], con.rest,
                                                           k.alpha[static_cast<int>(con.type)]);
                            }
                            const Csr& adj = cloth_.plan.adjacency[pass.adjacency];
                            const int32_t* off = adj.offsets.data();
                            const int32_t* ent = adj.entries.data();
#pragma omp for schedule(static)
                            for (int i = 0; i < n; ++i)
                                x[i] += jacobi_particle_scale(k.jacobi_scale, off[i + 1] - off[i]) *
                                        gather_jacobi(ent, off[i], off[i + 1], g, w[i]);
                            if (master) clock.mark(times_, Stage::SolveJacobi);
                        }
                    }

                    if (cloth_.contacts.active()) {  // the same answer on every thread
                        cloth_.contacts.apply(x, prev, w, n);  // self-collision, colliders
                        if (master) clock.mark(times_, Stage::Collision);
                    }
#pragma omp for schedule(static)
                    for (int i = 0; i < n; ++i) v[i] = substep_velocity(k, x[i], prev[i]);
                    if (master) clock.mark(times_, Stage::Velocity);
                }
                compute_normals(num_tris, n);
                if (master) clock.mark(times_, Stage::Normals);
            }
        }
        times_.total_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

private:
    // Called inside the parallel region: face normals, then each vertex gathers its faces.
    void compute_normals(int num_tris, int n) {
        const Vec3* x = cloth_.x.data();
        Vec3* fn = cloth_.face_n.data();
        const Triangle* tris = cloth_.triangles.data();
#pragma omp for schedule(static)
        for (int t = 0; t < num_tris; ++t) fn[t] = face_normal(x[tris[t].v[0]], x[tris[t].v[1]], x[tris[t].v[2]]);
        const int32_t* off = cloth_.vertex_tris.offsets.data();
        const int32_t* ent = cloth_.vertex_tris.entries.data();
        Vec3* normals = cloth_.normals.data();
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i) {
            Vec3 sum{};
            for (int e = off[i]; e < off[i + 1]; ++e) sum += fn[ent[e]];
            normals[i] = finish_normal(sum);
        }
    }

    int threads_;
};

}  // namespace

std::unique_ptr<Solver> make_omp_solver(int threads) { return std::make_unique<OmpSolver>(threads); }

}  // namespace drape
