// Soak: a seeded (deterministic) random script drives the Simulation API the way a user at the
// viewer does: drags and jumps, pins and unpins, parameter changes over their whole accepted
// ranges (compliance 0..1e-2, Jacobi scale up to its maximum, substeps 1..200, refused when
// too short), mode and backend switches, resets and scene rebuilds (grids and stress meshes).
// After every step: no error, finite, nothing but the held particle in the sphere or under the
// ground beyond the collision thickness. At the end of each scene the cloth is let go and its
// energy must not grow (the solve and contact dissipate). CI runs DRAPE_SOAK_SUBSTEPS = 4000 substeps
// of script per starting mode and backend (each scene's settling comes on top); by hand:
// DRAPE_SOAK_SUBSTEPS=100000 (docs/BENCHMARKS.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/plan.h"
#include "drape/scene.h"
#include "drape/simulation.h"
#include "drape/tunables.h"

namespace drape {
namespace {

long long soak_substeps() {
    const char* env = std::getenv("DRAPE_SOAK_SUBSTEPS");
    return env ? std::atoll(env) : 4000;
}

const char* const kBackends[] = {"serial", "omp"};
const char* const kMeshes[] = {"zipped_disc", "slivers", "needle_fan", "mixed_scales", "bowtie_fans"};

struct Tally {
    long long substeps = 0, steps = 0, drags = 0, pins = 0, param_changes = 0, refused = 0, switches = 0,
              scenes = 0, flown = 0;
    long long settled = 0;  // substeps of the settling after each scene (beyond the script's budget)
    double max_speed = 0.0, max_energy_gain = -1.0;
};

class Soak {
public:
    Soak(uint64_t seed, SolveMode mode, const std::string& backend) : rng_(seed), mode_(mode), backend_(backend) {}

    void run(long long budget) {
        rebuild();
        while (t_.substeps < budget && !::testing::Test::HasFatalFailure()) act();
        if (::testing::Test::HasFatalFailure()) return;
        settle();
    }
    const Tally& tally() const { return t_; }

private:
    double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
    // DRAPE_SOAK_TRACE=1 prints every action (to replay a failure by hand).
    template <class... A>
    void trace(const char* fmt, A... a) {
        static const bool on = std::getenv("DRAPE_SOAK_TRACE") != nullptr;
        if (on) {
            std::printf("  soak: ");
            std::printf(fmt, a...);
            std::printf("\n");
        }
    }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

    void rebuild() {
        if (sim_) settle();
        ClothModel m;
        if (pick(3) == 0) {
            Result<ClothModel> r = load_obj_cloth(std::string(DRAPE_STRESS_DIR) + "/" + kMeshes[pick(5)] + ".obj",
                                                  MeshOptions{});
            ASSERT_TRUE(r.ok()) << r.error();
            m = r.take();
            trace("mesh %s", m.name.c_str());
        } else {
            GridSpec g;
            g.nx = 4 + pick(20);
            g.ny = 4 + pick(20);
            g.spacing = static_cast<float>(uni(0.02, 0.08));
            m = build_grid(g).take();
            if (pick(2) == 0) apply_pins(m, Pins::TopCorners);
            trace("grid %dx%d spacing %.4f", g.nx, g.ny, g.spacing);
        }
        SolverOptions o;
        o.threads = 2;
        auto r = Simulation::create(std::move(m), SimParams{}, backend_, mode_, o);
        ASSERT_TRUE(r.ok()) << r.error();
        sim_ = r.take();
        ++t_.scenes;
    }

    void act() {
        const int a = pick(20);
        if (a < 9) return step(1 + pick(4));
        if (a < 12) return drag();
        if (a == 12) return trace("release"), sim_->release();
        if (a == 13) return pin();
        if (a < 16) return change_params();
        if (a == 16) return switch_mode();
        if (a == 17) return switch_backend();
        if (a == 18) return trace("reset"), sim_->reset();
        if (pick(4) == 0) rebuild();
    }

    void step(int frames) {
        trace("step %d", frames);
        const Status st = sim_->step(frames);
        ASSERT_TRUE(st.ok()) << st.error;
        t_.substeps += static_cast<long long>(frames) * sim_->params().substeps;
        ++t_.steps;
        check();
    }

    // Everything but the held particle (it sits where it is dragged) is in the scene.
    void check() {
        const ParticleState s = sim_->solver().get_state();
        const SimParams& p = sim_->params();
        for (size_t i = 0; i < s.x.size(); ++i) {
            const Vec3 x = s.x[i], v = s.v[i];
            ASSERT_TRUE(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)) << i;
            if (static_cast<int>(i) == sim_->grabbed()) continue;
            if (p.sphere) {
                ASSERT_GE(length(x - p.sphere_center), p.sphere_radius - p.thickness) << i;
            }
            ASSERT_GE(x.y, -p.thickness) << i;
            t_.max_speed = std::fmax(t_.max_speed, length(v));
        }
    }

    // Grab a random particle from above, or move the held one: mostly a step of up to 15 cm
    // (a mouse drag, into the sphere too), sometimes a jump to anywhere in the scene outside
    // the sphere (up to ~5 m in one frame).
    void drag() {
        const Vec3 c = sim_->params().sphere_center;
        const float keep_out = sim_->params().sphere_radius + 0.1f;
        if (sim_->grabbed() < 0) {
            const std::vector<Vec3> x = sim_->positions();
            const Vec3 at = x[pick(static_cast<int>(x.size()))];
            ray_ = Ray{at + Vec3{0.0f, 2.0f, 0.0f}, Vec3{0.0f, -1.0f, 0.0f}};
            if (!sim_->grab(ray_)) return;
            target_ = sim_->positions()[sim_->grabbed()];
            // drag() keeps the grab's depth along the ray (the held particle sits at the hit).
            depth_ = length(target_ - ray_.origin);
        }
        const bool jump = pick(5) == 0;
        Vec3 next;
        do {
            next = jump ? Vec3{static_cast<float>(uni(-1.5, 1.5)), static_cast<float>(uni(0.2, 3.5)),
                               static_cast<float>(uni(-1.5, 1.5))}
                        : target_ + Vec3{static_cast<float>(uni(-0.15, 0.15)), static_cast<float>(uni(-0.15, 0.15)),
                                         static_cast<float>(uni(-0.15, 0.15))};
        } while (jump && length(next - c) < keep_out);
        target_ = next;
        ray_.origin = target_ - ray_.dir * depth_;
        sim_->drag(ray_);
        trace("drag %d to %.3f %.3f %.3f%s", sim_->grabbed(), target_.x, target_.y, target_.z, jump ? " (jump)" : "");
        ++t_.drags;
    }

    void pin() {
        const int i = pick(sim_->model().num_particles());
        const bool on = pick(2) == 0;
        trace("pin %d %d", i, on ? 1 : 0);
        sim_->set_pinned(i, on);
        ++t_.pins;
    }

    void change_params() {
        SimParams p = sim_->params();
        switch (pick(3)) {
            case 0: {
                const int type = pick(kNumConstraintTypes);
                p.compliance[type] = pick(3) == 0 ? 0.0f : static_cast<float>(std::pow(10.0, uni(-9.0, -2.0)));
                break;
            }
            case 1: p.jacobi_scale = pick(4) == 0 ? kMaxJacobiScale : static_cast<float>(uni(0.01, kMaxJacobiScale)); break;
            default: p.substeps = 1 + pick(200); break;
        }
        const SimParams before = sim_->params();
        trace("params compliance %g %g %g scale %g substeps %d", p.compliance[0], p.compliance[1], p.compliance[2],
              p.jacobi_scale, p.substeps);
        const Status st = sim_->set_params(p);
        ++t_.param_changes;
        if (validate_params(p).empty()) {
            ASSERT_TRUE(st.ok()) << st.error;
        } else {  // refused whole: nothing changed
            ASSERT_FALSE(st.ok());
            ASSERT_EQ(sim_->params().substeps, before.substeps);
            ++t_.refused;
        }
    }

    void switch_mode() {
        const std::vector<SolveMode>& modes = solve_modes();
        sim_->set_mode(modes[pick(static_cast<int>(modes.size()))]);
        if (pick(2) == 0) sim_->set_hybrid_fraction(static_cast<float>(uni(0.0, 0.2)));
        trace("mode %s fraction %g", to_string(sim_->mode()), sim_->hybrid_fraction());
        ++t_.switches;
    }

    void switch_backend() {
        SolverOptions o;
        o.threads = 1 + pick(2);
        const char* b = kBackends[pick(2)];
        trace("backend %s %d", b, o.threads);
        const Status st = sim_->set_backend(b, o);
        ASSERT_TRUE(st.ok()) << st.error;
        ++t_.switches;
    }

    // Mechanical energy of the free particles (J, with masses 1 / w): kinetic plus gravity's.
    double energy() const {
        const ParticleState s = sim_->solver().get_state();
        const float g = -sim_->params().gravity.y;
        double e = 0.0;
        for (size_t i = 0; i < s.x.size(); ++i)
            if (s.inv_mass[i] > 0.0f) e += (0.5 * dot(s.v[i], s.v[i]) + g * s.x[i].y) / s.inv_mass[i];
        return e;
    }

    // True when a particle is beyond 32 m: there float32 positions space 4 um apart, and a
    // velocity taken as (x - p) / dt no longer resolves gravity's g dt^2 = 3.1 um per substep
    // (a cloth flung upwards keeps rising at constant speed: its energy "grows").
    bool flown() const {
        for (const Vec3& x : sim_->positions())
            if (std::fabs(x.x) > 32.0f || std::fabs(x.y) > 32.0f || std::fabs(x.z) > 32.0f) return true;
        return false;
    }

    // Let go: default parameters, no drag. After 1 s (the cloth's own recoil from what the
    // script did to it), its energy may not grow in the next 3 s: contact and the solve
    // dissipate. A solve that feeds energy in grows it without end; what a swinging, hanging
    // cloth shows is the PBD velocity estimate's jitter, measured within +-4 %, so 10 % is
    // the limit. A cloth the script flung out of the range float32 resolves is only checked
    // for being finite.
    void settle() {
        trace("settle");
        sim_->release();
        const SimParams p;
        ASSERT_TRUE(sim_->set_params(p).ok());
        Status st = sim_->step(60);
        ASSERT_TRUE(st.ok()) << st.error;
        check();
        const double e1 = energy();
        double top = e1;
        for (int f = 0; f < 18; ++f) {
            st = sim_->step(10);
            ASSERT_TRUE(st.ok()) << st.error;
            check();
            top = std::fmax(top, energy());
            trace("settle energy %.6g", energy());
        }
        t_.settled += 240LL * p.substeps;
        if (flown()) {
            ++t_.flown;
            return;
        }
        const double gain = (top - e1) / (std::fabs(e1) + 1.0);
        t_.max_energy_gain = std::fmax(t_.max_energy_gain, gain);
        EXPECT_LE(gain, 0.1) << "energy grew at rest: " << sim_->model().name << ", " << to_string(sim_->mode())
                             << ", " << sim_->solver().info().name << ", from " << e1 << " J to " << top << " J";
    }

    std::mt19937_64 rng_;
    SolveMode mode_;
    std::string backend_;
    std::unique_ptr<Simulation> sim_;
    Tally t_;
    Ray ray_;           // the held particle's ray
    Vec3 target_;       // where it is held
    float depth_ = 0.0f;
};

// One run per solve mode (solve_modes(): a new mode is soaked as it lands) and CPU backend;
// the seed follows the run's place in that list.
struct SoakCase {
    SolveMode mode;
    const char* backend;
    int index;
};

std::vector<SoakCase> soak_cases() {
    std::vector<SoakCase> cases;
    for (SolveMode m : solve_modes())
        for (const char* b : kBackends) cases.push_back({m, b, static_cast<int>(cases.size())});
    return cases;
}

class SoakRun : public ::testing::TestWithParam<SoakCase> {};

TEST_P(SoakRun, RandomScript) {
    const SolveMode mode = GetParam().mode;
    const char* backend = GetParam().backend;
    const long long budget = soak_substeps();
    Soak soak(20261215 + GetParam().index, mode, backend);
    soak.run(budget);
    const Tally& t = soak.tally();
    std::printf("[ soak     ] %-8s %-6s %lld substeps (+%lld settling), %lld steps, %lld drags, %lld pins, "
                "%lld param changes (%lld refused), %lld switches, %lld scenes (%lld flung out of range); "
                "max speed %.3g m/s, largest energy gain at rest %+.3f\n",
                to_string(mode), backend, t.substeps, t.settled, t.steps, t.drags, t.pins, t.param_changes, t.refused,
                t.switches, t.scenes, t.flown, t.max_speed, t.max_energy_gain);
    EXPECT_GE(t.substeps, budget);
    EXPECT_GT(t.drags, 0);
}

INSTANTIATE_TEST_SUITE_P(ModesAndBackends, SoakRun, ::testing::ValuesIn(soak_cases()),
                         [](const ::testing::TestParamInfo<SoakCase>& i) {
                             return std::string(to_string(i.param.mode)) + "_" + i.param.backend;
                         });

}  // namespace
}  // namespace drape
