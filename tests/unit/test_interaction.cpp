#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "drape/metrics.h"
#include "interaction_script.h"
#include "test_helpers.h"

namespace drape {

// A ray straight down through (x, z).
static Ray down_at(float x, float z) { return Ray{Vec3{x, 5.0f, z}, Vec3{0.0f, -1.0f, 0.0f}}; }

TEST(Interaction, PickFindsTheNearestVertexUnderTheRay) {
    ClothModel m = test::grid(10, 10);
    PickHit h = pick(m.triangles, m.positions, down_at(0.021f, -0.018f));
    ASSERT_GE(h.particle, 0);
    EXPECT_NEAR(m.positions[h.particle].x, 0.02f, 1e-6f);
    EXPECT_NEAR(m.positions[h.particle].z, -0.02f, 1e-6f);
    EXPECT_NEAR(h.t, 5.0f - 2.2f, 1e-5f);
    EXPECT_LT(pick(m.triangles, m.positions, down_at(3.0f, 0.0f)).particle, 0);  // beside the cloth
    EXPECT_LT(pick(m.triangles, m.positions, Ray{Vec3{0, 5, 0}, Vec3{0, 1, 0}}).particle, 0);  // away
}

TEST(Interaction, DragPullsTheParticleToTheRayDepthAndReleaseLetsItFall) {
    for (const char* backend : {"serial", "omp"}) {
        SimParams p;
        p.sphere = false;
        auto s = test::sim(test::grid(10, 10), backend, SolveMode::Coloring, 0, p);
        ASSERT_TRUE(s->grab(down_at(0.0f, 0.0f)));
        const int i = s->grabbed();
        ASSERT_GE(i, 0);
        // Move the ray sideways: the target is at the same depth (y = 2.2), and the particle,
        // pulled by the attachment with the cloth hanging from it and swinging below it, settles
        // there: over the second half second it is within 2 cm on average and never 4 cm away.
        // (One frame's distance is the swing's phase: the drag without a speed was 1.4 cm away
        // at frame 60 and 8.5 cm at frame 78, 5 cm on average.)
        s->drag(down_at(0.3f, 0.1f));
        EXPECT_FLOAT_EQ(s->drag_target().x, 0.3f);
        EXPECT_FLOAT_EQ(s->drag_target().y, 2.2f);
        EXPECT_FLOAT_EQ(s->drag_target().z, 0.1f);
        ASSERT_TRUE(s->step(60).ok());
        double sum = 0.0, most = 0.0;
        for (int f = 0; f < 30; ++f) {
            ASSERT_TRUE(s->step(1).ok());
            const double d = length(s->positions()[i] - s->drag_target());
            sum += d;
            most = std::max(most, d);
        }
        EXPECT_LT(sum / 30.0, 0.02) << backend;
        EXPECT_LT(most, 0.04) << backend;
        EXPECT_EQ(s->solver().get_state().inv_mass[i], 1.0f);  // it keeps its mass
        s->release();
        EXPECT_EQ(s->grabbed(), -1);
        const float y = s->positions()[i].y;
        ASSERT_TRUE(s->step(10).ok());
        EXPECT_LT(s->positions()[i].y, y - 0.01f);  // falls again
    }
}

TEST(Interaction, PinnedParticlesStayAndUnpinnedOnesFall) {
    SimParams p;
    p.sphere = false;
    auto s = test::sim(test::grid(20, 20), "omp", SolveMode::Hybrid, 0, p);
    const int far = s->model().num_particles() - 1;  // the opposite corner
    const Vec3 start = s->positions()[0];
    s->set_pinned(0, true);
    // It swings like a pendulum about the pin: track the far corner's lowest point.
    float lowest = start.y;
    for (int f = 0; f < 60; ++f) {
        ASSERT_TRUE(s->step(1).ok());
        const std::vector<Vec3> x = s->positions();
        ASSERT_EQ(x[0].x, start.x);  // exactly: a pinned particle is never written
        ASSERT_EQ(x[0].y, start.y);
        ASSERT_EQ(x[0].z, start.z);
        lowest = std::min(lowest, x[far].y);
    }
    EXPECT_LT(lowest, start.y - 0.2f);        // swung down...
    EXPECT_GT(lowest, start.y - 0.2f * 1.5f);  // ...but no further than the diagonal allows
    s->set_pinned(0, false);
    ASSERT_TRUE(s->step(10).ok());
    EXPECT_LT(s->positions()[0].y, start.y - 0.01f);
}

TEST(Interaction, SwitchingBackendKeepsTheStateBitwise) {
    auto a = test::sim(test::grid(20, 20), "serial", SolveMode::Hybrid);
    auto b = test::sim(test::grid(20, 20), "serial", SolveMode::Hybrid);
    ASSERT_TRUE(a->step(20).ok());
    ASSERT_TRUE(b->step(20).ok());
    ASSERT_TRUE(b->set_backend("omp").ok());
    EXPECT_EQ(b->solver().info().name, "omp");
    ASSERT_TRUE(a->step(20).ok());
    ASSERT_TRUE(b->step(20).ok());
    EXPECT_EQ(state_hash(a->positions()), state_hash(b->positions()));
    EXPECT_FALSE(b->set_backend("nonsense").ok());
    EXPECT_EQ(b->solver().info().name, "omp");  // unchanged on failure
}

// After pins, a drag and mode switches, a backend switched there and back again mid-run (what
// the cuda test does cuda -> omp -> cuda) gives the bits of a run that never switched.
TEST(Interaction, SwitchingBackendsThereAndBackAfterAnInteractionKeepsTheBits) {
    for (const char* there : {"omp", "serial"}) {
        const char* home = std::string(there) == "omp" ? "serial" : "omp";
        SCOPED_TRACE(std::string(home) + " -> " + there + " -> " + home);
        const ClothModel model = interaction_script::draped_cloth();
        auto a = test::sim(model, "serial", SolveMode::Coloring);
        auto b = test::sim(model, home, SolveMode::Coloring);
        interaction_script::interact(*a);
        interaction_script::interact(*b);
        ASSERT_EQ(state_hash(a->positions()), state_hash(b->positions()));
        ASSERT_TRUE(b->set_backend(there).ok());
        ASSERT_TRUE(b->step(3).ok());
        ASSERT_TRUE(b->set_backend(home).ok());
        ASSERT_TRUE(b->step(3).ok());
        ASSERT_TRUE(a->step(6).ok());
        const ParticleState sa = a->solver().get_state(), sb = b->solver().get_state();
        EXPECT_EQ(state_hash(sa.x), state_hash(sb.x));
        EXPECT_EQ(state_hash(sa.v), state_hash(sb.v));
    }
}

TEST(Interaction, SwitchingModeKeepsPositionsAndReplansOnly) {
    auto s = test::sim(test::grid(20, 20), "omp", SolveMode::Coloring);
    ASSERT_TRUE(s->step(15).ok());
    const ParticleState before = s->solver().get_state();
    s->set_mode(SolveMode::Jacobi);
    EXPECT_EQ(s->mode(), SolveMode::Jacobi);
    EXPECT_EQ(s->plan().passes.size(), 1u);
    const ParticleState after = s->solver().get_state();
    EXPECT_EQ(state_hash(after.x), state_hash(before.x));
    EXPECT_EQ(state_hash(after.v), state_hash(before.v));
    EXPECT_NE(state_hash(before.v), state_hash(std::vector<Vec3>(before.v.size())));  // moving
    ASSERT_TRUE(s->step(5).ok());
    s->reset();
    EXPECT_EQ(s->frame(), 0);
    EXPECT_EQ(state_hash(s->positions()), state_hash(s->model().positions));
}

TEST(Interaction, BackendSwitchCarriesPinsDragAndNormals) {
    auto s = test::sim(test::grid(12, 12), "serial", SolveMode::Coloring);
    s->set_pinned(3, true);
    ASSERT_TRUE(s->grab(down_at(0.0f, 0.0f)));
    const int held = s->grabbed();
    ASSERT_TRUE(s->step(5).ok());
    ASSERT_TRUE(s->set_backend("omp").ok());
    const ParticleState st = s->solver().get_state();
    EXPECT_EQ(st.inv_mass[3], 0.0f);
    EXPECT_EQ(st.inv_mass[held], 1.0f);  // held by the attachment, which the new backend has too
    EXPECT_EQ(s->grabbed(), held);
    std::vector<Vec3> n;
    s->solver().get_normals(n);
    ASSERT_EQ(n.size(), st.x.size());
    for (const Vec3& v : n) EXPECT_NEAR(length(v), 1.0f, 1e-5f);  // recomputed, not left empty
}

TEST(Interaction, UnpinRestoresAModelPinnedParticlesMass) {
    ClothModel m = test::grid(4, 4);
    for (float& w : m.inv_mass) w = 0.5f;  // mass 2 everywhere
    apply_pins(m, Pins::TopCorners);
    auto s = test::sim(m, "serial", SolveMode::Coloring);
    s->set_pinned(0, false);
    EXPECT_EQ(s->solver().get_state().inv_mass[0], 0.5f);
}

TEST(Interaction, DragDepthIsADistanceWhateverTheRayLength) {
    SimParams p;
    p.sphere = false;
    auto s = test::sim(test::grid(10, 10), "serial", SolveMode::Coloring, 0, p);
    ASSERT_TRUE(s->grab(down_at(0.0f, 0.0f)));
    s->drag(Ray{Vec3{0.1f, 5.0f, 0.0f}, Vec3{0.0f, -2.0f, 0.0f}});  // same line, longer direction
    EXPECT_NEAR(s->drag_target().y, 2.2f, 1e-5f);
    ASSERT_TRUE(s->step(1).ok());
    s->drag(Ray{Vec3{NAN, 5.0f, 0.0f}, Vec3{0.0f, -1.0f, 0.0f}});  // ignored
    EXPECT_NEAR(s->drag_target().y, 2.2f, 1e-5f);
    EXPECT_FALSE(s->grab(Ray{Vec3{0, 5, 0}, Vec3{0, 0, 0}}));
    ASSERT_TRUE(s->step(1).ok());
}

TEST(Interaction, ParametersAreValidated) {
    auto s = test::sim(test::grid(4, 4), "serial", SolveMode::Coloring);
    SimParams p = s->params();
    p.substeps = 0;
    EXPECT_FALSE(s->set_params(p).ok());
    p = s->params();
    p.friction = NAN;
    EXPECT_FALSE(s->set_params(p).ok());
    p = s->params();
    p.substeps = 300;  // 0.056 ms substeps: below what float32 positions resolve
    EXPECT_FALSE(s->set_params(p).ok());
    p = s->params();
    p.frame_dt = 1e-30f;
    EXPECT_FALSE(s->set_params(p).ok());
    p = s->params();
    p.jacobi_scale = 0.25f;
    EXPECT_TRUE(s->set_params(p).ok());
    EXPECT_FLOAT_EQ(s->params().jacobi_scale, 0.25f);
}

TEST(Interaction, RestoringAStateContinuesBitwiseAsTheFirstRun) {
    for (const char* backend : {"serial", "omp"}) {
        auto s = test::sim(test::grid(12, 12), backend, SolveMode::Hybrid);
        s->set_pinned(0, true);
        ASSERT_TRUE(s->step(10).ok());
        const ParticleState at10 = s->state();
        ASSERT_TRUE(s->step(15).ok());
        const uint64_t first = state_hash(s->positions());
        s->set_pinned(0, false);  // changed after frame 10: the restore brings the pin back
        const Vec3 middle = s->positions()[6 * 13 + 6];
        ASSERT_TRUE(s->grab(down_at(middle.x, middle.z)));
        ASSERT_TRUE(s->restore(at10, 10).ok());
        EXPECT_EQ(s->frame(), 10);
        EXPECT_EQ(s->grabbed(), -1);
        EXPECT_EQ(s->inv_masses()[0], 0.0f);
        ASSERT_TRUE(s->step(15).ok());
        EXPECT_EQ(state_hash(s->positions()), first) << backend;
        ParticleState wrong = at10;
        wrong.x.pop_back();
        EXPECT_FALSE(s->restore(wrong, 3).ok());
        EXPECT_EQ(at10.tether_reach.size(), at10.x.size());  // pinned: the tethers' reach goes with it
        ParticleState short_reach = at10;
        short_reach.tether_reach.pop_back();
        EXPECT_FALSE(s->restore(short_reach, 3).ok());
        EXPECT_EQ(s->frame(), 25);  // a refused restore changes nothing
    }
}

}  // namespace drape
