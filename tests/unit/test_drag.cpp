// The mouse drag as a user does it (issue 20): a draped 60x60 cloth of 5 cm cells, its top
// edge pulled up over 2 s and let go. The drag is a compliant attachment (the drag stage), so
// it neither pulls a spike nor stores the energy that threw the cloth after release.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "drape/metrics.h"
#include "test_helpers.h"

namespace drape {
namespace {

// Kinetic and potential energy (J, model masses; potential against gravity) and the centre of
// mass height of the cloth's free particles.
struct Energy {
    double kinetic = 0.0, total = 0.0, com_y = 0.0;
};
Energy energy(const Simulation& s) {
    const ParticleState st = s.state();
    const double g = -s.params().gravity.y;
    Energy e;
    double mass = 0.0;
    for (size_t i = 0; i < st.x.size(); ++i) {
        if (st.inv_mass[i] == 0.0f) continue;
        const double m = 1.0 / st.inv_mass[i];
        e.kinetic += 0.5 * m * static_cast<double>(dot(st.v[i], st.v[i]));
        e.com_y += m * st.x[i].y;
        mass += m;
    }
    e.total = e.kinetic + g * e.com_y;
    e.com_y /= mass;
    return e;
}

struct DragRun {
    double max_stretch = 0.0;          // while dragging
    Energy at_release;
    double max_kinetic_after = 0.0;    // over the 3 s after release
    double max_total_after = -1e300;
    double max_com_after = -1e300;
    double max_stretch_after = 0.0;
    double max_com_while_dragging = -1e300;
};

// Drapes 1 s, pulls the middle of the edge z = min up by `lift` m over 2 s, lets go, 3 s more.
DragRun drag_and_release(const char* backend, SolveMode mode, float lift, int drape_frames, int drag_frames,
                         SimParams params = SimParams{}, int ramp_frames = 120) {
    GridSpec g;
    g.nx = g.ny = 60;
    g.spacing = 0.05f;
    Result<ClothModel> m = build_grid(g);
    EXPECT_TRUE(m.ok());
    auto s = test::sim(m.take(), backend, mode, 0, params);
    EXPECT_TRUE(s->step(drape_frames).ok());
    const int held = 30;  // row 0, column 30
    EXPECT_TRUE(s->grab_particle(held));
    const Vec3 start = s->positions()[held];
    DragRun r;
    for (int f = 1; f <= drag_frames; ++f) {
        const float ramp = std::min(1.0f, static_cast<float>(f) / static_cast<float>(ramp_frames));  // up, then held
        s->drag_to(start + Vec3{0.0f, lift * ramp, 0.0f});
        EXPECT_TRUE(s->step(1).ok());
        r.max_stretch = std::max(r.max_stretch, stretch_error(s->model(), s->positions()).max);
        r.max_com_while_dragging = std::max(r.max_com_while_dragging, energy(*s).com_y);
    }
    s->release();
    r.at_release = energy(*s);
    for (int f = 0; f < 180; ++f) {
        EXPECT_TRUE(s->step(1).ok());
        const Energy e = energy(*s);
        r.max_kinetic_after = std::max(r.max_kinetic_after, e.kinetic);
        r.max_total_after = std::max(r.max_total_after, e.total);
        r.max_com_after = std::max(r.max_com_after, e.com_y);
        r.max_stretch_after = std::max(r.max_stretch_after, stretch_error(s->model(), s->positions()).max);
    }
    std::printf("%s %s drape %d drag %d lift %.2f: stretch %.3f while, %.3f after; release KE %.3f, max KE after %.3f; E %.3f -> max %.3f; "
                "com %.3f (max dragging %.3f) -> max %.3f\n",
                backend, to_string(mode), drape_frames, drag_frames, lift, r.max_stretch, r.max_stretch_after, r.at_release.kinetic,
                r.max_kinetic_after, r.at_release.total, r.max_total_after, r.at_release.com_y, r.max_com_while_dragging,
                r.max_com_after);
    return r;
}

// The issue's drag: the edge pulled up 1 m over 2 s while the cloth slides off the sphere
// (the lecture's friction 0.01, the default when the issue was filed) and hangs from it, held
// 2 s, let go. With the default 0.4 the cloth stays on the sphere and the sum below gains
// ~0.02 % after release: it leaves out the stretch the pull stored in the cloth, which the
// release gives back; the centre of mass checks hold there too (the next test). The energy
// sum is checked on the spring alone (drag_damping 0): the drag's dashpot stills the hanging
// cloth (KE at release 577 J, against 5554 J swinging on the spring), so the release gives back
// the stretch of a cloth hanging at rest, +0.01 % of the sum, as at the default friction. With
// the dashpot the centre of mass checks hold (the last run).
TEST(Drag, PullingAnEdgeUpAndLettingGoAddsNoEnergy) {
    SimParams params;
    params.friction = 0.01f;
    params.drag_damping = 0.0f;
    for (const char* backend : {"serial", "omp"}) {
        const DragRun r = drag_and_release(backend, SolveMode::Hybrid, 1.0f, 10, 240, params);
        EXPECT_LT(r.max_stretch, 0.5);  // the cloth's own stretch where it hangs, no spike
        // After release the cloth falls: gravity turns height into motion, so the kinetic
        // energy alone grows, but kinetic plus potential never does, and the centre of mass
        // never rises above where the drag took it.
        EXPECT_LE(r.max_total_after, r.at_release.total);
        EXPECT_LE(r.max_com_after, r.max_com_while_dragging);
        EXPECT_LT(r.max_stretch_after, 0.5);
    }
    params.drag_damping = kDragDamping;
    const DragRun damped = drag_and_release("serial", SolveMode::Hybrid, 1.0f, 10, 240, params);
    EXPECT_LT(damped.max_stretch, 0.5);
    EXPECT_LE(damped.max_com_after, damped.max_com_while_dragging);
    EXPECT_LE(damped.max_com_after, damped.at_release.com_y);
    EXPECT_LT(damped.max_stretch_after, 0.5);
}

// The same drag at the default friction (the cloth stays on the sphere): let go, the cloth's
// centre of mass never rises above where it was let go nor above where the drag took it.
TEST(Drag, AtTheDefaultFrictionTheReleasedClothNeverRises) {
    const DragRun r = drag_and_release("serial", SolveMode::Hybrid, 1.0f, 10, 240);
    EXPECT_LT(r.max_stretch, 0.5);
    EXPECT_LE(r.max_com_after, r.max_com_while_dragging);
    EXPECT_LE(r.max_com_after, r.at_release.com_y);
    EXPECT_LT(r.max_stretch_after, 0.5);
}

// A flick: the target jumps 2 m up at once and is held there 1.5 s, then let go (the drag
// follows it at 2 m/s: 1 s on its way, let go then the cloth still rises, 4 cm above where it was
// let go and below where the drag took it). A kinematic drag put the particle there in one frame
// (max stretch 1.3 in hybrid, 3.3 in Jacobi) and the cloth rose after release (its centre of mass
// 0.2 m above where it was let go, hybrid).
TEST(Drag, AFlickIsAPullNotATeleport) {
    const DragRun h = drag_and_release("serial", SolveMode::Hybrid, 2.0f, 60, 90, SimParams{}, 1);
    EXPECT_LT(h.max_stretch, 0.8);
    EXPECT_LE(h.max_com_after, h.at_release.com_y);
    EXPECT_LE(h.max_total_after, h.at_release.total);
    const DragRun j = drag_and_release("serial", SolveMode::Jacobi, 2.0f, 60, 90, SimParams{}, 1);
    EXPECT_LT(j.max_stretch, 1.0);
    EXPECT_LE(j.max_com_after, j.at_release.com_y);
}

// The held particle keeps its mass (the attachment pulls it; the cloth's weight is not hung
// on an immovable point) and follows the target, and letting go keeps its velocity.
TEST(Drag, TheHeldParticleKeepsItsMassAndFollows) {
    for (const char* backend : {"serial", "omp"}) {
        SimParams p;
        p.sphere = false;
        auto s = test::sim(test::grid(10, 10), backend, SolveMode::Coloring, 0, p);
        ASSERT_TRUE(s->grab_particle(60));
        const Vec3 target = s->positions()[60] + Vec3{0.0f, 0.3f, 0.0f};
        s->drag_to(target);
        ASSERT_TRUE(s->step(60).ok());
        EXPECT_EQ(s->solver().get_state().inv_mass[60], 1.0f) << backend;
        // A 0.1 m cloth of 121 particles hangs from it: within a few cm of the target.
        EXPECT_LT(length(s->positions()[60] - target), 0.05f) << backend;
        s->drag_to(target + Vec3{0.5f, 0.0f, 0.0f});
        ASSERT_TRUE(s->step(5).ok());
        const Vec3 v = s->solver().get_state().v[60];
        s->release();
        EXPECT_EQ(s->grabbed(), -1);
        const Vec3 after = s->solver().get_state().v[60];
        EXPECT_TRUE(after.x == v.x && after.y == v.y && after.z == v.z) << backend;  // not zeroed
        EXPECT_GT(v.x, 0.1f) << backend;  // it was moving toward the new target
    }
}

}  // namespace
}  // namespace drape

namespace drape {
namespace {

// The issue's cloth draped 5 s over the sphere, at rest (computed once: serial and omp give the
// same bits), and a simulation of it on `backend`.
ClothModel issue_cloth() {
    GridSpec g;
    g.nx = g.ny = 60;
    g.spacing = 0.05f;
    return build_grid(g).take();
}
const ParticleState& rested_cloth() {
    static const ParticleState rest = [] {
        auto s = test::sim(issue_cloth(), "serial", SolveMode::Hybrid);
        EXPECT_TRUE(s->step(300).ok());
        return s->state();
    }();
    return rest;
}
std::unique_ptr<Simulation> rested(const char* backend) {
    auto s = test::sim(issue_cloth(), backend, SolveMode::Hybrid);
    EXPECT_TRUE(s->restore(rested_cloth(), 300).ok());
    return s;
}

double free_mass(const Simulation& s) {
    double m = 0.0;
    for (float w : s.inv_masses()) m += w > 0.0f ? 1.0 / w : 0.0;
    return m;
}

// The mouse jumped 2 m up at once: the anchor follows at the drag speed (never further a frame)
// and the held particle at about that speed. Before the drag had a speed the particle was pulled
// toward the jumped target at once (13.6 m/s from the edge in bench/drag_study.cpp).
TEST(DragSpeed, AJumpedTargetIsFollowedAtTheDragSpeed) {
    for (const char* backend : {"serial", "omp"}) {
        auto s = rested(backend);
        const int edge = 30;  // the middle of the edge z = min, as in bench/drag_study.cpp
        ASSERT_TRUE(s->grab_particle(edge));
        const Vec3 target = s->positions()[edge] + Vec3{0.0f, 2.0f, 0.0f};
        s->drag_to(target);
        const float speed = s->params().drag_speed, per_frame = speed * s->params().frame_dt;
        double held_speed = 0.0;
        int arrived = -1;
        for (int f = 1; f <= 90; ++f) {
            const Vec3 before = s->drag_anchor();
            ASSERT_TRUE(s->step(1).ok());
            const Vec3 a = s->drag_anchor();
            ASSERT_LE(length(a - before), per_frame * 1.0001f) << backend << " frame " << f;
            ASSERT_LE(length(target - a), length(target - before)) << backend << ": the anchor went back";
            if (arrived < 0 && a.x == target.x && a.y == target.y && a.z == target.z) arrived = f;
            held_speed = std::max(held_speed, static_cast<double>(length(s->state().v[edge])));
        }
        // 2 m at 2 m/s: a second, within a frame's rounding.
        EXPECT_NEAR(arrived, std::ceil(2.0f / per_frame), 1) << backend;
        // A spring whose end starts moving at V swings its mass up to 2 V (V (1 - cos wt) without
        // damping): 1.3 V here, 1.8 V held on edge of the sphere.
        EXPECT_LT(held_speed, 2.0 * speed) << backend;
    }
}

// The same jump let go a sixth of a second in, mid-pull: the cloth has no more kinetic energy
// at release, nor in the 3 s after (it falls back onto the sphere), than the whole cloth moving
// at the drag's speed. Before, it had 10 times that at release (77600 J for a 3721 kg cloth,
// 7442 J at 2 m/s) and was thrown 0.14 m above where the drag had taken it.
TEST(DragSpeed, LettingGoMidPullLeavesNoMoreEnergyThanTheDragsSpeedGives) {
    for (const char* backend : {"serial", "omp"}) {
        auto s = rested(backend);
        const int edge = 30;
        ASSERT_TRUE(s->grab_particle(edge));
        s->drag_to(s->positions()[edge] + Vec3{0.0f, 2.0f, 0.0f});
        double highest = energy(*s).com_y;
        for (int f = 0; f < 10; ++f) {
            ASSERT_TRUE(s->step(1).ok());
            highest = std::max(highest, energy(*s).com_y);
        }
        s->release();
        const double v = s->params().drag_speed, bound = 0.5 * free_mass(*s) * v * v;
        const Energy at = energy(*s);
        EXPECT_LE(at.kinetic, bound) << backend;
        double kinetic = 0.0, com = -1e300;
        for (int f = 0; f < 180; ++f) {
            ASSERT_TRUE(s->step(1).ok());
            const Energy e = energy(*s);
            kinetic = std::max(kinetic, e.kinetic);
            com = std::max(com, e.com_y);
        }
        std::printf("%s: KE at release %.1f J, most after %.1f J, bound %.1f J; centre of mass %.4f m -> %.4f m\n",
                    backend, at.kinetic, kinetic, bound, highest, com);
        EXPECT_LE(kinetic, bound) << backend;
    }
}

}  // namespace
}  // namespace drape
