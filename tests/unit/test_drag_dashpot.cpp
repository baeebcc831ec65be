// The drag's dashpot (SimParams::drag_damping, common/dashpot_math.h): a cloth lifted whole and
// let go while it bounces on the drag's spring is not thrown above where it was let go; the
// dashpot's change is the same for every particle and only takes energy in the anchor's frame;
// its sum has the same bits on one thread or many and in the oracle's plain loops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/dashpot_math.h"
#include "cpu_test_util.h"
#include "drape/metrics.h"
#include "drape/tunables.h"
#include "oracle/reference_solver.h"
#include "test_helpers.h"

namespace drape {
namespace {

// The centre of mass of the free particles (m).
Vec3 centre_of_mass(const Simulation& s) {
    const ParticleState st = s.state();
    double m = 0.0, c[3] = {0.0, 0.0, 0.0};
    for (size_t i = 0; i < st.x.size(); ++i) {
        if (st.inv_mass[i] == 0.0f) continue;
        const double mi = 1.0 / st.inv_mass[i];
        c[0] += mi * st.x[i].x;
        c[1] += mi * st.x[i].y;
        c[2] += mi * st.x[i].z;
        m += mi;
    }
    return Vec3{static_cast<float>(c[0] / m), static_cast<float>(c[1] / m), static_cast<float>(c[2] / m)};
}

struct Lift {
    double far_y = 0.0;        // the far edge's middle half a second in (m)
    double com_arrive = 0.0;   // the centre of mass's height when the anchor arrived (m)
    double com_release = 0.0;  // at release
    double rise = 0.0;         // the highest in the 2 s after release less com_release
};

// bench/drag_study.cpp's lift: the 60x60 cloth of 5 cm cells draped 5 s on the sphere, grabbed
// at its edge (particle 30), the target 4 m up at once (the anchor rises at 2 m/s for 2 s until
// the cloth hangs clear), let go `after` frames after the anchor arrived.
Lift lift(float damping, int after) {
    GridSpec g;
    g.nx = g.ny = 60;
    g.spacing = 0.05f;
    SimParams p;
    p.drag_damping = damping;
    auto s = test::sim(build_grid(g).take(), "serial", SolveMode::Hybrid, 0, p);
    EXPECT_TRUE(s->step(300).ok());
    const int held = 30;
    EXPECT_TRUE(s->grab_particle(held));
    s->drag_to(s->positions()[held] + Vec3{0.0f, 4.0f, 0.0f});
    const int arrive = static_cast<int>(std::ceil(4.0 / kDragSpeed / p.frame_dt));
    Lift r;
    EXPECT_TRUE(s->step(30).ok());
    r.far_y = s->positions()[60 * 61 + 30].y;
    EXPECT_TRUE(s->step(arrive - 30).ok());
    r.com_arrive = centre_of_mass(*s).y;
    EXPECT_TRUE(s->step(after).ok());
    s->release();
    r.com_release = centre_of_mass(*s).y;
    double top = r.com_release;
    for (int f = 0; f < 120; ++f) {
        EXPECT_TRUE(s->step(1).ok());
        top = std::max(top, static_cast<double>(centre_of_mass(*s).y));
    }
    r.rise = top - r.com_release;
    std::printf("damping %.1f after %d: far edge at 0.5 s %.3f, com at arrival %.3f, at release %.3f, rise %+.3f m\n",
                damping, after, r.far_y, r.com_arrive, r.com_release, r.rise);
    return r;
}

// Let go 12 frames after the anchor arrived, the worst of docs/BENCHMARKS.md's table for the
// spring alone: the cloth then rises 0.55 m above where it was let go (moving up at ~3 m/s).
// With the default damping it rises at most 2 cm, and the lift still follows the hand as the
// spring alone does: the far edge lies on the sphere as long (within 1 cm half a second in: the
// dashpot never pushes the cloth after the hand) and the centre of mass is no more than 5 cm
// below the spring's when the anchor arrives (it is braked only where it overshoots the hand).
TEST(DragDashpot, ALiftLetGoMidBounceIsNotThrownUp) {
    const Lift spring = lift(0.0f, 12), damped = lift(kDragDamping, 12);
    EXPECT_GT(spring.rise, 0.3);  // what the dashpot is for
    EXPECT_LE(damped.rise, 0.02);
    EXPECT_NEAR(damped.far_y, spring.far_y, 0.01);
    EXPECT_GT(damped.com_arrive, spring.com_arrive - 0.05);
}

// The dashpot on random particles (masses 0.5-2 kg, some pinned, a common drift and each its own
// velocity up to 3 m/s, an anchor moving at up to 2 m/s): the same move for every free particle
// (the cloth keeps its shape: the motion about the centre of mass unchanged), none for a pinned
// one; the kinetic energy never up, in the anchor's frame nor (the centre of mass's) in the
// world's; where the cloth outruns the anchor the relative mean velocity down by 1 - f.
TEST(DragDashpot, AUniformChangeThatOnlyRemovesEnergyInTheAnchorsFrame) {
    SimParams p;
    p.drag_damping = 40.0f;  // a large rate: f = 2.2 % a substep, far from rounding
    const SubstepConsts c = make_substep_consts(p);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int braked = 0, left = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const int n = 100 + 97 * trial;  // from under a chunk to many, with a partial last one
        std::vector<float> w(n);
        const Vec3 anchor{u(rng), 2.0f + u(rng), u(rng)}, target = anchor + Vec3{u(rng), u(rng), u(rng)};
        const Vec3 anchor_v = (drag_anchor_step(c, anchor, target) - anchor) * c.inv_dt;
        // Every other trial the cloth lags the anchor (half its velocity), else any drift.
        const Vec3 drift = trial % 2 == 1 ? anchor_v * 0.5f : Vec3{3.0f * u(rng), 3.0f * u(rng), 3.0f * u(rng)};
        std::vector<Vec3> v(n), v4(n);  // v4: as the integrate leaves it, g dt added to the free
        for (int i = 0; i < n; ++i) {
            w[i] = i % 13 == 5 ? 0.0f : 1.0f / (1.25f + 0.75f * u(rng));
            v[i] = drift + Vec3{3.0f * u(rng), 3.0f * u(rng), 3.0f * u(rng)};
            v4[i] = w[i] == 0.0f ? v[i] : v[i] + c.gravity_dt;
        }
        std::vector<DashpotSum> chunks(dashpot_chunks(n));
        for (int k = 0; k < static_cast<int>(chunks.size()); ++k)
            chunks[k] = dashpot_chunk_sum(k * kDashpotChunk, n, [&](int i) { return v4[i]; }, [&](int i) { return w[i]; });
        const Vec3 dv = dashpot_shift(c, dashpot_total(chunks.data(), static_cast<int>(chunks.size())), 1.0f, anchor,
                                      target) * c.inv_dt;
        // In double: the centre of mass's velocity relative to the anchor's, and the kinetic
        // energy in the anchor's frame and about the centre of mass, before and after.
        double com_speed = 0.0, outruns = 0.0;
        auto measure = [&](Vec3 change, double& rel_mean, double& ke_anchor, double& ke_internal) {
            double m = 0.0, mv[3] = {0, 0, 0};
            for (int i = 0; i < n; ++i) {
                if (w[i] == 0.0f) continue;
                const double mi = 1.0 / w[i];
                const Vec3 vi = v[i] + change;
                mv[0] += mi * vi.x, mv[1] += mi * vi.y, mv[2] += mi * vi.z, m += mi;
            }
            const double V[3] = {mv[0] / m, mv[1] / m, mv[2] / m};
            const double a[3] = {anchor_v.x, anchor_v.y, anchor_v.z};
            com_speed = std::sqrt(V[0] * V[0] + V[1] * V[1] + V[2] * V[2]);
            outruns = V[0] * (V[0] - a[0]) + V[1] * (V[1] - a[1]) + V[2] * (V[2] - a[2]);  // V.(V - v_a)
            rel_mean = std::sqrt((V[0] - a[0]) * (V[0] - a[0]) + (V[1] - a[1]) * (V[1] - a[1]) + (V[2] - a[2]) * (V[2] - a[2]));
            ke_anchor = ke_internal = 0.0;
            for (int i = 0; i < n; ++i) {
                if (w[i] == 0.0f) continue;
                const Vec3 vi = v[i] + change;
                const double x[3] = {vi.x, vi.y, vi.z};
                for (int d = 0; d < 3; ++d) {
                    ke_anchor += 0.5 / w[i] * (x[d] - a[d]) * (x[d] - a[d]);
                    ke_internal += 0.5 / w[i] * (x[d] - V[d]) * (x[d] - V[d]);
                }
            }
        };
        double rel0, ka0, ki0, rel1, ka1, ki1;
        measure(Vec3{}, rel0, ka0, ki0);
        const double speed0 = com_speed, outruns0 = outruns;
        measure(dv, rel1, ka1, ki1);
        EXPECT_LE(ka1, ka0) << "n " << n;
        EXPECT_LE(com_speed, speed0 * (1.0 + 1e-6)) << "n " << n;
        EXPECT_NEAR(ki1, ki0, 1e-6 * ki0) << "n " << n;
        if (outruns0 > 0.1 * rel0 * rel0) {  // well inside s = 1 (-2 V.dv / |dv|^2 >= 20 / f)
            EXPECT_NEAR(rel1, (1.0 - c.drag_damping) * rel0, 1e-5 * (1.0 + rel0)) << "n " << n;
            ++braked;
        } else if (outruns0 < 0.0) {  // the cloth lags the anchor: the dashpot leaves it
            EXPECT_EQ(dv.x, 0.0f);
            EXPECT_EQ(dv.y, 0.0f);
            EXPECT_EQ(dv.z, 0.0f);
            ++left;
        }
    }
    EXPECT_GT(braked, 3);
    EXPECT_GT(left, 3);
    // A cloth at rest is never moved, whatever the anchor does.
    const Vec3 rest = dashpot_shift(c, DashpotSum{c.gravity_dt.x, c.gravity_dt.y, c.gravity_dt.z, 1.0f}, 1.0f,
                                    Vec3{}, Vec3{0.0f, 1.0f, 0.0f});
    EXPECT_EQ(rest.x, 0.0f);
    EXPECT_EQ(rest.y, 0.0f);
    EXPECT_EQ(rest.z, 0.0f);
    // A held particle that is pinned: the drag moves nothing, nor does the dashpot.
    const Vec3 none = dashpot_shift(c, DashpotSum{5.0f, 1.0f, 0.0f, 2.0f}, 0.0f, Vec3{}, Vec3{1.0f, 0.0f, 0.0f});
    EXPECT_EQ(none.x, 0.0f);
    EXPECT_EQ(none.y, 0.0f);
    EXPECT_EQ(none.z, 0.0f);
}

using test::same_bits;

// A drag on a 53x41 cloth (2173 particles: 9 chunks, the last partial), with some pins so some
// terms are zero: grabbed, pulled up and sideways a bit further every frame, let go. The states
// of every frame while held, then after release.
std::vector<ParticleState> drag_run(const ClothModel& model, SolveMode mode, std::unique_ptr<Solver> s,
                                    float damping = kDragDamping) {
    const PassPlan plan = make_plan(model, color_constraints(model), mode, kDefaultHybridFraction);
    SimParams p;
    p.drag_damping = damping;
    s->load(model, plan, p);
    const SubstepConsts c = make_substep_consts(p);
    for (int i = 0; i < model.num_particles(); i += 211) s->set_particle(i, model.positions[i], 0.0f);
    std::vector<ParticleState> out;
    s->step(5);
    FrameInputs in;
    in.attached = 1000;
    const Vec3 start = s->get_state().x[1000];
    in.anchor = start;
    for (int f = 1; f <= 24; ++f) {
        in.target = start + Vec3{0.02f * f, 0.1f * f, 0.0f};
        s->set_inputs(in);
        s->step(1);
        out.push_back(s->get_state());
        for (int k = 0; k < p.substeps; ++k) in.anchor = drag_anchor_step(c, in.anchor, in.target);  // as the solver left it
    }
    in.attached = -1;
    s->set_inputs(in);
    s->step(4);
    out.push_back(s->get_state());
    return out;
}

std::vector<ParticleState> drag_run(const ClothModel& model, SolveMode mode, const std::string& backend, int threads) {
    SolverOptions o;
    o.threads = threads;
    auto solver = create_solver(backend, o);
    EXPECT_TRUE(solver.ok()) << solver.error();
    return drag_run(model, mode, solver.take());
}

void expect_same(const std::vector<ParticleState>& a, const std::vector<ParticleState>& b, const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (size_t f = 0; f < a.size(); ++f) {
        EXPECT_TRUE(same_bits(a[f].x, b[f].x)) << what << ": positions of frame " << f;
        EXPECT_TRUE(same_bits(a[f].v, b[f].v)) << what << ": velocities of frame " << f;
    }
}

// During a drag the dashpot's sum gives serial's bits on omp at 8, 4, 2 and 1 threads (each
// thread its own chunks, every thread the same total) and in the oracle's plain loops. The
// largest team first: Debian's libomp (LLVM 14) leaks a team's buffers when one process's team
// grows from four threads to eight (a plain `omp parallel` program shows it), which the ASan
// stage's LeakSanitizer would report; a team that shrinks leaks nothing.
TEST(DragDashpot, OmpAndTheOracleEqualSerialDuringADrag) {
    const ClothModel model = test::grid(53, 41);
    for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Jacobi}) {
        SCOPED_TRACE(to_string(mode));
        const std::vector<ParticleState> ref = drag_run(model, mode, "serial", 0);
        auto undamped = create_solver("serial", {});
        ASSERT_TRUE(undamped.ok());
        EXPECT_FALSE(same_bits(drag_run(model, mode, undamped.take(), 0.0f).back().x, ref.back().x))
            << "the dashpot changed nothing";
        for (int n : {8, 4, 2, 1}) expect_same(drag_run(model, mode, "omp", n), ref, "omp " + std::to_string(n));
        expect_same(drag_run(model, mode, make_reference_solver()), ref, "oracle");
    }
}

}  // namespace
}  // namespace drape
