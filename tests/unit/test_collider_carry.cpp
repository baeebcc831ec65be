// Colliders handled by hand (Simulation::move_collider, attach_particles): a moved collider
// goes at most kMaxColliderDragSpeed a frame and arrives exactly where asked; the cloth resting
// on a box moved that way goes with it (placed at once instead, the box leaves it behind); the
// same moves give the same bits on serial and omp; what cannot be moved by hand is refused; and
// particles attached where they lie follow the collider exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "drape/collider_motion.h"
#include "drape/metrics.h"
#include "drape/scene.h"
#include "drape/scene_file.h"
#include "drape/simulation.h"
#include "drape/tunables.h"
#include "moving_scenes.h"

namespace drape {
namespace {

// The box scene settled for 2 s (moving_scenes::box_rest_scene, the viewer's carry test's too).
std::unique_ptr<Simulation> cloth_on_box(const std::string& backend = "serial", int threads = 0) {
    const SceneDesc d = moving_scenes::box_rest_scene(backend, threads);
    auto cloth = build_cloth(d);
    EXPECT_TRUE(cloth.ok()) << cloth.error();
    auto sim = create_simulation(d, cloth.take());
    EXPECT_TRUE(sim.ok()) << sim.error();
    std::unique_ptr<Simulation> s = sim.take();
    EXPECT_TRUE(s->step(120).ok());
    return s;
}

Vec3 centre_of_mass(const Simulation& sim) {
    const std::vector<Vec3> x = sim.positions();
    Vec3 c{};
    for (const Vec3& p : x) c = c + p;
    return c * (1.0f / static_cast<float>(x.size()));
}

TEST(ColliderCarry, AMovedColliderGoesAtMostTheBoundAFrameAndArrives) {
    auto sim = cloth_on_box();
    const Vec3 start = sim->params().colliders[0].center;
    const Vec3 goal = start + Vec3{0.3f, 0.0f, 0.1f};
    ASSERT_TRUE(sim->move_collider(0, goal));
    EXPECT_EQ(sim->collider_goal(0).x, goal.x);
    const float bound = kMaxColliderDragSpeed * sim->params().frame_dt;
    const int needed = static_cast<int>(std::ceil(length(goal - start) / bound));
    for (int f = 0; f < needed + 5; ++f) {
        const Vec3 before = sim->params().colliders[0].center;
        ASSERT_TRUE(sim->step(1).ok());
        const Vec3 after = sim->params().colliders[0].center;
        EXPECT_LE(length(after - before), bound * 1.0001f) << "frame " << f;
        if (f < needed - 1) {
            EXPECT_NE(after.x, goal.x) << "arrived early, at frame " << f;
        }
    }
    const Vec3 end = sim->params().colliders[0].center;
    EXPECT_EQ(end.x, goal.x);
    EXPECT_EQ(end.y, goal.y);
    EXPECT_EQ(end.z, goal.z);
    EXPECT_EQ(sim->params().colliders[0].motion.kind, MotionKind::None) << "at rest where it was put";
}

TEST(ColliderCarry, FrictionCarriesTheClothAPlacedBoxLeavesBehind) {
    auto carried = cloth_on_box();
    auto placed = cloth_on_box();
    const Vec3 com0 = centre_of_mass(*carried);
    const float top = [&] {
        float y = -1e30f;
        for (const Vec3& p : carried->positions()) y = std::fmax(y, p.y);
        return y;
    }();
    const Vec3 goal = carried->params().colliders[0].center + Vec3{0.3f, 0.0f, 0.0f};
    ASSERT_TRUE(carried->move_collider(0, goal));
    SimParams moved = placed->params();
    moved.colliders[0].center = goal;
    ASSERT_TRUE(placed->set_params(moved).ok());
    for (int f = 0; f < 80; ++f) {
        ASSERT_TRUE(carried->step(1).ok());
        for (const Vec3& p : carried->positions()) ASSERT_LE(p.y, top + 1e-3f) << "frame " << f << ": it rose";
    }
    ASSERT_TRUE(placed->step(80).ok());
    const float dx = centre_of_mass(*carried).x - com0.x;
    EXPECT_NEAR(dx, 0.3f, 0.03f) << "the carried cloth's centre follows the box within 10 %";
    EXPECT_LT(centre_of_mass(*placed).x - com0.x, 0.15f) << "a box placed at once leaves the cloth behind";
}

TEST(ColliderCarry, TheSameMovesGiveTheSameBitsOnSerialAndOmp) {
    auto serial = cloth_on_box("serial");
    auto omp = cloth_on_box("omp", 2);
    for (Simulation* s : {serial.get(), omp.get()}) {
        ASSERT_TRUE(s->move_collider(0, Vec3{0.2f, 0.55f, 0.0f}));
        ASSERT_TRUE(s->step(7).ok());
        ASSERT_TRUE(s->move_collider(0, Vec3{-0.1f, 0.5f, 0.05f}));  // turned round on the way
        ASSERT_TRUE(s->step(40).ok());
    }
    EXPECT_EQ(state_hash(serial->positions()), state_hash(omp->positions()));
    EXPECT_EQ(serial->params().colliders[0].center.x, -0.1f);
}

TEST(ColliderCarry, WhatCannotBeMovedByHandIsRefused) {
    auto sim = cloth_on_box();
    EXPECT_FALSE(sim->move_collider(1, Vec3{}));
    EXPECT_FALSE(sim->move_collider(-1, Vec3{}));
    EXPECT_FALSE(sim->move_collider(0, Vec3{NAN, 0.0f, 0.0f}));
    EXPECT_FALSE(sim->move_collider(0, Vec3{2.0f * kMaxSceneExtent, 0.0f, 0.0f}));
    SimParams p = sim->params();
    p.colliders[0].attach.region = ColliderAttach::Region::Within;  // held where the cloth starts
    p.colliders[0].attach.within = 0.01f;
    ASSERT_TRUE(sim->set_params(p).ok());
    EXPECT_FALSE(sim->move_collider(0, Vec3{0.1f, 0.5f, 0.0f}));
    p.colliders[0].attach = ColliderAttach{};
    p.colliders[0].motion.kind = MotionKind::Velocity;
    p.colliders[0].motion.velocity = Vec3{0.1f, 0.0f, 0.0f};
    ASSERT_TRUE(sim->set_params(p).ok());
    EXPECT_FALSE(sim->move_collider(0, Vec3{0.1f, 0.5f, 0.0f}));
    EXPECT_EQ(sim->collider_goal(0).x, 0.0f);
    EXPECT_FALSE(sim->attach_particles(0, {sim->model().num_particles()}).ok());
    EXPECT_FALSE(sim->attach_particles(3, {0}).ok());
}

TEST(ColliderCarry, AttachedParticlesFollowTheColliderFromWhereTheyLie) {
    auto sim = cloth_on_box();
    const std::vector<Vec3> rest = sim->positions();
    const std::vector<int> held = {0, 12 * 26 + 12, 26 * 26 - 1};  // two corners and the middle
    ASSERT_TRUE(sim->attach_particles(0, held).ok());
    for (int p : held) EXPECT_EQ(sim->inv_masses()[static_cast<size_t>(p)], 0.0f);
    ASSERT_TRUE(sim->move_collider(0, Vec3{0.1f, 0.7f, 0.0f}));  // up 0.2 m and along 0.1 m
    ASSERT_TRUE(sim->step(60).ok());
    const Vec3 d = sim->params().colliders[0].center - Vec3{0.0f, 0.5f, 0.0f};
    ASSERT_NEAR(d.y, 0.2f, 1e-6f);
    const std::vector<Vec3> x = sim->positions();
    for (int p : held) {
        const Vec3 want = rest[static_cast<size_t>(p)] + d;
        EXPECT_NEAR(x[static_cast<size_t>(p)].x, want.x, 1e-4f) << "particle " << p;
        EXPECT_NEAR(x[static_cast<size_t>(p)].y, want.y, 1e-4f) << "particle " << p;
        EXPECT_NEAR(x[static_cast<size_t>(p)].z, want.z, 1e-4f) << "particle " << p;
    }
    EXPECT_GT(centre_of_mass(*sim).y, rest[12 * 26 + 12].y + 0.1f) << "the cloth is lifted by what is held";
    // Reset: held where they start, the box where it was left.
    sim->reset();
    const std::vector<Vec3> x0 = sim->positions();
    EXPECT_EQ(sim->params().colliders[0].attach.particles, held);
    ASSERT_TRUE(sim->step(1).ok());
    const std::vector<Vec3> x1 = sim->positions();
    for (int p : held) EXPECT_EQ(x1[static_cast<size_t>(p)].y, x0[static_cast<size_t>(p)].y) << "held still";
}

// A scene file's attach list: read, written back the same, run with those particles held; a
// list out of order, of non-integers or naming a particle the cloth lacks is one clear error.
TEST(ColliderCarry, AnAttachListInASceneFile) {
    const std::string text = R"({"cloth": {"grid": [4, 4], "spacing": 0.1, "height": 1.0}, "sphere": {"on": false},
        "colliders": [{"type": "box", "center": [0, 0.5, 0], "half_extents": [0.1, 0.1, 0.1],
                       "attach": {"particles": [0, 4, 24]}}]})";
    auto scene = parse_scene_file(text);
    ASSERT_TRUE(scene.ok()) << scene.error();
    const ColliderAttach& a = scene.value().params.colliders[0].attach;
    EXPECT_EQ(a.region, ColliderAttach::Region::Listed);
    EXPECT_EQ(a.particles, (std::vector<int>{0, 4, 24}));
    auto again = parse_scene_file(write_scene_file(scene.value()));
    ASSERT_TRUE(again.ok()) << again.error();
    EXPECT_EQ(again.value().params.colliders[0].attach.particles, a.particles);
    auto cloth = build_cloth(scene.value());
    ASSERT_TRUE(cloth.ok()) << cloth.error();
    auto sim = create_simulation(scene.value(), cloth.take());
    ASSERT_TRUE(sim.ok()) << sim.error();
    const std::vector<Vec3> x0 = sim.value()->positions();
    ASSERT_TRUE(sim.value()->step(10).ok());
    const std::vector<Vec3> x = sim.value()->positions();
    for (int p : a.particles) EXPECT_EQ(x[static_cast<size_t>(p)].y, x0[static_cast<size_t>(p)].y) << "held";
    EXPECT_LT(x[12].y, x0[12].y) << "a free one falls";

    for (const char* bad : {"[4, 0]", "[1, 1]", "[-1]", "[0.5]", "3"}) {
        std::string t = text;
        t.replace(t.find("[0, 4, 24]"), 10, bad);
        auto s = parse_scene_file(t);
        ASSERT_FALSE(s.ok()) << bad;
        EXPECT_NE(s.error().find("particles"), std::string::npos) << s.error();
    }
    std::string beyond = text;
    beyond.replace(beyond.find("[0, 4, 24]"), 10, "[0, 25]");
    auto s = parse_scene_file(beyond);
    ASSERT_TRUE(s.ok()) << s.error();
    auto c = build_cloth(s.value());
    ASSERT_TRUE(c.ok());
    auto refused = create_simulation(s.value(), c.take());
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().find("particle 25 is beyond the cloth's 25 particles"), std::string::npos)
        << refused.error();
}

}  // namespace
}  // namespace drape
