#include "oracle/reference_solver.h"

#include <chrono>

#include "common/cpu_info.h"
#include "common/dashpot_math.h"
#include "common/host_cloth.h"
#include "drape/coloring.h"
#include "drape/tunables.h"

namespace drape {
namespace {

// The state and its handling (load, set_state, checkpoints) are the CPU backends' HostCloth;
// only step() is the oracle's own.
class ReferenceSolver final : public HostSolver {
public:
    BackendInfo info() const override { return BackendInfo{"reference", cpu_model_name(), 1}; }

    void step(int frames) override {
        times_ = StageTimes{};
        const auto start = std::chrono::steady_clock::now();
        StageClock clock;
        cloth_.refresh_tethers();
        for (int f = 0; f < frames; ++f) {
            for (int s = 0; s < cloth_.params.substeps; ++s) {
                integrate();
                clock.mark(times_, Stage::Integrate);
                if (cloth_.params.air.on) air();
                const int held = cloth_.inputs.attached;
                if (held >= 0) {
                    FrameInputs& in = cloth_.inputs;
                    if (cloth_.params.drag_damping > 0.0f) dashpot();
                    in.anchor = drag_anchor_step(cloth_.consts, in.anchor, in.target);
                    cloth_.x[held] = attachment_position(cloth_.consts, cloth_.x[held], cloth_.w[held], in.anchor);
                }
                clock.mark(times_, Stage::Forces);
                for (const Pass& pass : cloth_.plan.passes) {
                    // A tiled pass in plan order is its tiles one after the other, each color
                    // by color: Gauss-Seidel over the range, as an independent pass.
                    if (pass.jacobi()) solve_jacobi(pass);
                    else solve_independent(pass);
                    clock.mark(times_, pass.jacobi() ? Stage::SolveJacobi : Stage::SolveColored);
                }
                if (cloth_.tethered()) {
                    tether();
                    clock.mark(times_, Stage::Forces);
                }
                if (cloth_.contacts.active()) {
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
        for (int i = 0; i < cloth_.n(); ++i)
            integrate_particle(cloth_.consts, cloth_.w[i], cloth_.x[i], cloth_.v[i], cloth_.prev[i]);
    }

    // Every triangle's vertex force from the predicted positions and velocities, scattered to
    // its vertices in triangle order (the order the backends gather in); free particles move.
    void air() {
        sums_.assign(cloth_.n(), Vec3{});
        for (const Triangle& t : cloth_.triangles) {
            const Vec3 f = air_vertex_force(cloth_.air, cloth_.x[t.v[0]], cloth_.x[t.v[1]], cloth_.x[t.v[2]],
                                            cloth_.v[t.v[0]], cloth_.v[t.v[1]], cloth_.v[t.v[2]], cloth_.inputs.wind);
            for (int k = 0; k < 3; ++k) sums_[t.v[k]] += f;
        }
        for (int i = 0; i < cloth_.n(); ++i)
            if (cloth_.w[i] != 0.0f) cloth_.x[i] += air_move(cloth_.air, cloth_.w[i], sums_[i]);
    }

    // The drag's dashpot: the chunks' sums in chunk order, then every free particle moved.
    void dashpot() {
        const int n = cloth_.n();
        chunks_.resize(dashpot_chunks(n));
        for (int k = 0; k < static_cast<int>(chunks_.size()); ++k)
            chunks_[k] = dashpot_chunk_sum(k * kDashpotChunk, n, [&](int i) { return cloth_.v[i]; },
                                           [&](int i) { return cloth_.w[i]; });
        const FrameInputs& in = cloth_.inputs;
        const Vec3 shift = dashpot_shift(cloth_.consts, dashpot_total(chunks_.data(), static_cast<int>(chunks_.size())),
                                         cloth_.w[in.attached], in.anchor, in.target);
        for (int i = 0; i < n; ++i)
            if (cloth_.w[i] != 0.0f) cloth_.x[i] += shift;
    }

    // Every tethered particle back within reach of its pin, in particle order.
    void tether() {
        for (int i = 0; i < cloth_.n(); ++i) {
            const int k = cloth_.tethers.pin[i];
            if (k >= 0)
                cloth_.x[i] = tether_position(cloth_.x[i], cloth_.x[k], cloth_.tethers.rest[i], cloth_.tethers.reach[i]);
        }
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

    // Every constraint reads the same positions; its direction goes to both particles' Gram
    // matrices, then its correction, scaled by the smaller of the two rates, to both
    // particles' sums (constraint_math.h).
    void solve_jacobi(const Pass& pass) {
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

    std::vector<JacobiTerm> terms_;  // per-constraint Jacobi terms
    std::vector<JacobiGram> grams_;  // per-particle Jacobi direction sums
    std::vector<Vec3> d_;            // per-particle Jacobi moves
    std::vector<Vec3> sums_;         // per-particle air forces
    std::vector<DashpotSum> chunks_;  // the dashpot's chunk sums
};

}  // namespace

std::unique_ptr<Solver> make_reference_solver() { return std::make_unique<ReferenceSolver>(); }

std::vector<Vec3> reference_positions(const ClothModel& model, const SimParams& params, SolveMode mode, int frames) {
    std::unique_ptr<Solver> s = make_reference_solver();
    s->load(model, make_plan(model, color_constraints(model), mode, kDefaultHybridFraction), params);
    for (int f = 0; f < frames; ++f) s->step(1);
    std::vector<Vec3> x;
    s->get_positions(x);
    return x;
}

}  // namespace drape
