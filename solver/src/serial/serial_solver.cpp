// Single-threaded backend, two ways through the same substep:
//   - the reference (SolverOptions::reference): each stage is the plain loop from the seed's
//     pseudocode, one particle or constraint at a time, with the formulas of
//     common/constraint_math.h. Jacobi scatters each constraint's direction and correction
//     into per-particle sums in constraint order, exactly the order the parallel backends
//     gather in.
//   - the default: the vector kernels of cpu/cpu_kernels.h over the same ranges, with the end
//     of a substep (surfaces, velocity) folded into the next substep's integrate. Same float operations in
//     the same order, so the same bits (tests/test_cpu_kernels.cpp); the omp backend runs
//     these kernels on each thread's share.
// Both run the contacts (self-collision, colliders: common/host_contacts.h) after the passes,
// before the velocity update, when any are on.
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

    void load(const ClothModel& m, const PassPlan& p, const SimParams& s) override {
        HostSolver::load(m, p, s);
        regroup();
    }
    void set_plan(const PassPlan& p) override {
        HostSolver::set_plan(p);
        regroup();
    }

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
    void regroup() {
        rows_.clear();
        for (const Csr& adj : cloth_.plan.adjacency) rows_.push_back(cpu::make_jacobi_rows(adj, cloth_.plan.constraints));
    }

    void step_reference(int frames, StageClock& clock) {
        for (int f = 0; f < frames; ++f) {
            for (int s = 0; s < cloth_.params.substeps; ++s) {
                integrate();
                clock.mark(times_, Stage::Integrate);
                for (const Pass& pass : cloth_.plan.passes) {
                    if (pass.independent || pass.tiled()) {  // a tiled pass's order: tile by tile, color by color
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
        // Every constraint reads the same positions; its direction goes to both particles'
        // Gram matrices, then its correction, scaled by the smaller of the two rates, to both
        // particles' sums (constraint_math.h).
        const SubstepConsts& c = cloth_.consts;
        const int n = cloth_.n();
        grams_.assign(n, JacobiGram{});
        terms_.resize(cloth_.plan.constraints.size());
        for (int k = pass.begin; k < pass.end; ++k) {
            const DistanceConstraint& con = cloth_.plan.constraints[k];
            terms_[k] = jacobi_term(cloth_.x[con.a], cloth_.x[con.b], cloth_.w[con.a], cloth_.w[con.b], con.rest,
                                      c.alpha[static_cast<int>(con.type)]);
            gram_add(grams_[con.a], terms_[k].n);
            gram_add(grams_[con.b], terms_[k].n);
        }
        for (int i = 0; i < n; ++i) cloth_.rate[i] = jacobi_rate(grams_[i], c.jacobi_scale);
        d_.assign(n, Vec3{});
        for (int k = pass.begin; k < pass.end; ++k) {
            const DistanceConstraint& con = cloth_.plan.constraints[k];
            jacobi_scale_term(terms_[k], jacobi_fraction(cloth_.rate[con.a], cloth_.rate[con.b]));
            jacobi_add(d_[con.a], terms_[k], cloth_.w[con.a], false);
            jacobi_add(d_[con.b], terms_[k], cloth_.w[con.b], true);
        }
        for (int i = 0; i < n; ++i) cloth_.x[i] += d_[i];
    }

    void update_velocities() {
        for (int i = 0; i < cloth_.n(); ++i)
            cloth_.v[i] = finish_substep(cloth_.consts, cloth_.w[i], cloth_.x[i], cloth_.prev[i]);
    }

    // The same substeps through the vector kernels. Substep s is finished (surfaces, v) at
    // the start of substep s + 1, and each frame's last one before its normals.
    void step_kernels(int frames, StageClock& clock) {
        const int n = cloth_.n();
        cloth_.pack();
        const cpu::ParticleArrays p = cloth_.particles();
        const cpu::ConstraintArrays k = cloth_.constraints();
        const SubstepConsts& c = cloth_.consts;
        for (int f = 0; f < frames; ++f) {
            for (int s = 0; s < cloth_.params.substeps; ++s) {
                cpu::integrate(c, p, 0, n, s > 0);
                clock.mark(times_, Stage::Integrate);
                for (const Pass& pass : cloth_.plan.passes) {
                    if (pass.tiled()) {
                        cpu::solve_tiled(k, cloth_.tiles(pass.tiling), p.xw, 0, cloth_.plan.tilings[pass.tiling].num_tiles());
                        clock.mark(times_, Stage::SolveColored);
                    } else if (pass.independent) {
                        cpu::solve_colored(k, p.xw, pass.begin, pass.end);
                        clock.mark(times_, Stage::SolveColored);
                    } else {
                        cpu::JacobiRows& rows = rows_[pass.adjacency];
                        cpu::jacobi_pass(c, rows, cloth_.rate.data(), p.w, p.xw);
                        clock.mark(times_, Stage::SolveJacobi);
                    }
                }
                if (cloth_.contacts.active()) {  // on the kernels' arrays: p4 holds the substep's start
                    cloth_.contacts.apply(ContactArrays{p.xw, p.p4, 4, p.w}, n);
                    clock.mark(times_, Stage::Collision);
                }
            }
            if (cloth_.params.substeps > 0) cpu::velocity(c, p, 0, n);
            clock.mark(times_, Stage::Velocity);
            cloth_.unpack_x(0, n);
            cloth_.compute_normals();
            clock.mark(times_, Stage::Normals);
        }
        if (frames > 0 && cloth_.params.substeps > 0) cloth_.unpack_v(0, n);
    }

    bool reference_;
    std::vector<cpu::JacobiRows> rows_;  // per Jacobi adjacency of the plan (kernels)
    std::vector<JacobiTerm> terms_;  // per-constraint Jacobi terms (reference)
    std::vector<JacobiGram> grams_;  // per-particle Jacobi direction sums (reference)
    std::vector<Vec3> d_;            // per-particle Jacobi moves (reference)
};

}  // namespace

std::unique_ptr<Solver> make_serial_solver(bool reference) { return std::make_unique<SerialSolver>(reference); }

}  // namespace drape
