// Single-threaded backend, two ways through the same substep:
//   - the reference (SolverOptions::reference): each stage is the plain loop from the seed's
//     pseudocode, one particle or constraint at a time, with the formulas of
//     common/constraint_math.h. Jacobi scatters each constraint's correction into a
//     per-particle sum in constraint order, exactly the order the parallel backends gather in.
//   - the default: the vector kernels of cpu/cpu_kernels.h over the same ranges, with the
//     velocity update folded into the next substep's integrate. Same float operations in
//     the same order, so the same bits (tests/test_cpu_kernels.cpp); the omp backend runs
//     these kernels on each thread's share.
#include "serial/serial_solver.h"

#include <chrono>

#include "common/cpu_info.h"
#include "common/host_cloth.h"
#include "cpu/cpu_kernels.h"

namespace drape {
namespace {

class SerialSolver final : public HostSolver {
public:
    explicit SerialSolver(bool reference) : reference_(reference) {}

    BackendInfo info() const override { return BackendInfo{"serial", cpu_model_name(), 1}; }

    void step(int frames) override {
        times_ = StageTimes{};
        const auto start = std::chrono::steady_clock::now();
        StageClock clock;
        if (reference_) step_reference(frames, clock);
        else step_kernels(frames, clock);
        times_.total_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

private:
    void step_reference(int frames, StageClock& clock) {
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
                update_velocities();
                clock.mark(times_, Stage::Velocity);
            }
            cloth_.compute_normals();
            clock.mark(times_, Stage::Normals);
        }
    }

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

    // The same substeps through the vector kernels. v of substep s is computed at the start
    // of substep s + 1 (from the same x and prev), and once more after the last one.
    void step_kernels(int frames, StageClock& clock) {
        const int n = cloth_.n();
        cloth_.pack();
        const cpu::ParticleArrays p = cloth_.particles();
        const cpu::ConstraintArrays k = cloth_.constraints();
        const SubstepConsts& c = cloth_.consts;
        Vec3* g = cloth_.g.data();
        for (int f = 0; f < frames; ++f) {
            for (int s = 0; s < cloth_.params.substeps; ++s) {
                cpu::integrate(c, p, 0, n, f > 0 || s > 0);
                clock.mark(times_, Stage::Integrate);
                for (const Pass& pass : cloth_.plan.passes) {
                    if (pass.independent) {
                        cpu::solve_colored(k, p.xw, pass.begin, pass.end);
                        clock.mark(times_, Stage::SolveColored);
                    } else {
                        cpu::jacobi_corrections(k, p.xw, g, pass.begin, pass.end);
                        cpu::jacobi_apply(c, cloth_.plan.adjacency[pass.adjacency], g, p.w, p.xw, 0, n);
                        clock.mark(times_, Stage::SolveJacobi);
                    }
                }
            }
            cloth_.unpack_x(0, n);
            cloth_.compute_normals();
            clock.mark(times_, Stage::Normals);
        }
        if (frames > 0 && cloth_.params.substeps > 0) {
            cpu::velocity(c, p, 0, n);
            cloth_.unpack_v(0, n);
        }
        clock.mark(times_, Stage::Velocity);
    }

    bool reference_;
    std::vector<Vec3> d_;  // Jacobi sums (reference)
};

}  // namespace

std::unique_ptr<Solver> make_serial_solver(bool reference) { return std::make_unique<SerialSolver>(reference); }

}  // namespace drape
