// Reference backend. Each stage is the plain loop from the seed's pseudocode; the omp and
// cuda backends must reproduce its results (bitwise on the CPU). Jacobi here scatters each
// constraint's correction into a per-particle sum in constraint order, which is exactly
// the order the parallel backends gather in.
#include "serial/serial_solver.h"

#include <chrono>

#include "common/cpu_info.h"
#include "common/host_cloth.h"

namespace drape {
namespace {

class SerialSolver final : public HostSolver {
public:
    BackendInfo info() const override { return BackendInfo{"serial", cpu_model_name(), 1}; }

    void step(int frames) override {
        times_ = StageTimes{};
        const auto start = std::chrono::steady_clock::now();
        StageClock clock;
        for (int f = 0; f < frames; ++f) {
            for (int s = 0; s < cloth_.params.substeps; ++s) {
                integrate();
                clock.mark(times_, Stage::Integrate);
                for (const Pass& pass : cloth_.plan.passes) {
                    if (pass.independent) {
                        solve_independent(pass);
                        clock.mark(times_, Stage::SolveColored);
                    } else {
                        solve_jacobi(pass);
                        clock.mark(times_, Stage::SolveJacobi);
                    }
                }
                if (cloth_.contacts.active()) {  // else no stage at all: its time is 0
                    cloth_.contacts.apply(cloth_.x.data(), cloth_.prev.data(), cloth_.w.data(), cloth_.n());
                    clock.mark(times_, Stage::Collision);
                }
                update_velocities();
                clock.mark(times_, Stage::Velocity);
            }
            cloth_.compute_normals();
            clock.mark(times_, Stage::Normals);
        }
        times_.total_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

private:
    void integrate() {
        for (int i = 0; i < cloth_.n(); ++i) integrate_particle(cloth_.consts, cloth_.w[i], cloth_.x[i], cloth_.v[i], cloth_.prev[i]);
    }

    void solve_independent(const Pass& pass) {
        for (int k = pass.begin; k < pass.end; ++k) {
            const DistanceConstraint& con = cloth_.plan.constraints[k];
            const float wa = cloth_.w[con.a], wb = cloth_.w[con.b];
            const Vec3 g = distance_correction(cloth_.x[con.a], cloth_.x[con.b], wa, wb, con.rest,
                                               cloth_.consts.alpha[static_cast<int>(con.type)]);
            cloth_.x[con.a] += wa * g;
            cloth_.x[con.b] -= wb * g;
        }
    }

    void solve_jacobi(const Pass& pass) {
        // Every constraint reads the same positions; corrections are summed, then scaled.
        d_.assign(cloth_.x.size(), Vec3{});
        for (int k = pass.begin; k < pass.end; ++k) {
            const DistanceConstraint& con = cloth_.plan.constraints[k];
            const float wa = cloth_.w[con.a], wb = cloth_.w[con.b];
            const Vec3 g = distance_correction(cloth_.x[con.a], cloth_.x[con.b], wa, wb, con.rest,
                                               cloth_.consts.alpha[static_cast<int>(con.type)]);
            d_[con.a] += wa * g;
            d_[con.b] -= wb * g;
        }
        // The scale shrinks for particles with many corrections (tunables.h, kJacobiFullValence).
        const std::vector<int32_t>& count = cloth_.plan.adjacency[pass.adjacency].offsets;
        for (int i = 0; i < cloth_.n(); ++i)
            cloth_.x[i] += jacobi_particle_scale(cloth_.consts.jacobi_scale, count[i + 1] - count[i]) * d_[i];
    }

    void update_velocities() {
        for (int i = 0; i < cloth_.n(); ++i) cloth_.v[i] = substep_velocity(cloth_.consts, cloth_.x[i], cloth_.prev[i]);
    }

    std::vector<Vec3> d_;  // Jacobi sums
};

}  // namespace

std::unique_ptr<Solver> make_serial_solver() { return std::make_unique<SerialSolver>(); }

}  // namespace drape
