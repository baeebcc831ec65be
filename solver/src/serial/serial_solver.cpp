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

class SerialSolver final : public Solver {
public:
    BackendInfo info() const override { return BackendInfo{"serial", cpu_model_name(), 1}; }
    void load(const ClothModel& m, const PassPlan& p, const SimParams& s) override { c_.load(m, p, s); }
    void set_plan(const PassPlan& p) override { c_.set_plan(p); }
    void set_params(const SimParams& s) override { c_.set_params(s); }
    ParticleState get_state() const override { return c_.get_state(); }
    void set_state(const ParticleState& s) override { c_.set_state(s); }
    void get_positions(std::vector<Vec3>& out) const override { out = c_.x; }
    void get_normals(std::vector<Vec3>& out) const override { out = c_.normals; }
    void set_particle(int i, Vec3 pos, float w) override { c_.set_particle(i, pos, w); }
    bool finite() const override { return c_.finite(); }
    StageTimes stage_times() const override { return times_; }

    void step(int frames) override {
        times_ = StageTimes{};
        const auto start = std::chrono::steady_clock::now();
        StageClock clock;
        for (int f = 0; f < frames; ++f) {
            for (int s = 0; s < c_.params.substeps; ++s) {
                integrate();
                clock.mark(times_, Stage::Integrate);
                for (const Pass& pass : c_.plan.passes) {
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
            compute_normals();
            clock.mark(times_, Stage::Normals);
        }
        times_.total_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

private:
    void integrate() {
        for (int i = 0; i < c_.n(); ++i) integrate_particle(c_.consts, c_.w[i], c_.x[i], c_.v[i], c_.prev[i]);
    }

    void solve_independent(const Pass& pass) {
        for (int k = pass.begin; k < pass.end; ++k) {
            const DistanceConstraint& con = c_.plan.constraints[k];
            const float wa = c_.w[con.a], wb = c_.w[con.b];
            const Vec3 g = distance_correction(c_.x[con.a], c_.x[con.b], wa, wb, con.rest,
                                               c_.consts.alpha[static_cast<int>(con.type)]);
            c_.x[con.a] += wa * g;
            c_.x[con.b] -= wb * g;
        }
    }

    void solve_jacobi(const Pass& pass) {
        // Every constraint reads the same positions; corrections are summed, then scaled.
        d_.assign(c_.x.size(), Vec3{});
        for (int k = pass.begin; k < pass.end; ++k) {
            const DistanceConstraint& con = c_.plan.constraints[k];
            const float wa = c_.w[con.a], wb = c_.w[con.b];
            const Vec3 g = distance_correction(c_.x[con.a], c_.x[con.b], wa, wb, con.rest,
                                               c_.consts.alpha[static_cast<int>(con.type)]);
            d_[con.a] += wa * g;
            d_[con.b] -= wb * g;
        }
        for (int i = 0; i < c_.n(); ++i) c_.x[i] += c_.consts.jacobi_scale * d_[i];
    }

    void update_velocities() {
        for (int i = 0; i < c_.n(); ++i) c_.v[i] = substep_velocity(c_.consts, c_.x[i], c_.prev[i]);
    }

    void compute_normals() {
        for (Vec3& n : c_.normals) n = Vec3{};
        for (const Triangle& t : c_.triangles) {
            const Vec3 fn = face_normal(c_.x[t.v[0]], c_.x[t.v[1]], c_.x[t.v[2]]);
            for (int j = 0; j < 3; ++j) c_.normals[t.v[j]] += fn;
        }
        for (Vec3& n : c_.normals) n = finish_normal(n);
    }

    HostCloth c_;
    std::vector<Vec3> d_;  // Jacobi sums
    StageTimes times_;
};

}  // namespace

std::unique_ptr<Solver> make_serial_solver() { return std::make_unique<SerialSolver>(); }

}  // namespace drape
