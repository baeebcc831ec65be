// Moving colliders and attachments: friction carries a cloth on a sliding box, a bar lifts
// the cloth it holds (its particles exactly where the bar's frame puts them), the poses of
// each motion, serial == omp for any thread count, and bad motion keys refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/collider_frames.h"
#include "drape/collider_motion.h"
#include "drape/metrics.h"
#include "drape/scene_file.h"
#include "moving_scenes.h"
#include "test_helpers.h"

namespace drape {
namespace {

using namespace moving_scenes;

Vec3 mean_of(const std::vector<Vec3>& v) {
    double s[3] = {0, 0, 0};
    for (const Vec3& p : v) {
        s[0] += p.x;
        s[1] += p.y;
        s[2] += p.z;
    }
    const double n = static_cast<double>(v.size());
    return Vec3{static_cast<float>(s[0] / n), static_cast<float>(s[1] / n), static_cast<float>(s[2] / n)};
}

TEST(ColliderMotion, PosesOfEachKind) {
    Collider box = box_collider(Vec3{1, 2, 3}, Vec3{0.1f, 0.1f, 0.1f}, Vec3{0, 90, 0});
    RigidPose p = collider_pose(box, 5.0);
    EXPECT_DOUBLE_EQ(p.center[0], 1.0);  // no motion: where its fields put it
    EXPECT_NEAR(p.r[0][2], 1.0, 1e-12);  // local z along world x after 90 degrees about y
    box.motion.kind = MotionKind::Velocity;
    box.motion.velocity = Vec3{1, 0, -2};
    box.motion.angular_velocity_deg = Vec3{0, 0, 45};
    p = collider_pose(box, 2.0);
    EXPECT_NEAR(p.center[0], 3.0, 1e-6);
    EXPECT_NEAR(p.center[2], -1.0, 1e-6);
    // 90 degrees about z after the field's 90 about y: local z (world x at rest) now along y.
    EXPECT_NEAR(p.r[1][2], 1.0, 1e-9);
    Collider bar = capsule_collider(Vec3{-1, 0, 0}, Vec3{1, 0, 0}, 0.1f);
    bar.motion.kind = MotionKind::Keyframes;
    bar.motion.keys = {MotionKey{1.0f, Vec3{0, 0, 0}, Vec3{}}, MotionKey{3.0f, Vec3{0, 2, 0}, Vec3{0, 0, 90}}};
    EXPECT_NEAR(collider_pose(bar, 0.0).center[1], 0.0, 1e-12);  // before the first key: at it
    EXPECT_NEAR(collider_pose(bar, 2.0).center[1], 1.0, 1e-6);   // linear half way
    EXPECT_NEAR(collider_pose(bar, 9.0).center[1], 2.0, 1e-6);   // after the last: at it
    bar.motion.smooth = true;
    EXPECT_NEAR(collider_pose(bar, 1.5).center[1], 2.0 * (0.0625 * 3 - 2 * 0.015625), 1e-6);  // smoothstep(1/4)
    const Collider at = collider_at(bar, 3.0);  // turned 90 about z: the bar stands upright
    EXPECT_NEAR(at.a.x, 0.0f, 1e-6f);
    EXPECT_NEAR(at.a.y, 1.0f, 1e-6f);
    EXPECT_NEAR(at.b.y, 3.0f, 1e-6f);
}

// The surface's displacement over each substep is in the items: a still collider's carried
// point is the point itself (the bits of a static scene), a moving one's moves with it.
TEST(ColliderMotion, CarriedPointFollowsTheSurface) {
    Collider box = carry_params().colliders[0];
    ColliderFrames f;
    f.set({box}, make_collider_set({box}), 10, 0.1);
    f.fill(0.0);
    const ColliderItem& it = f.items(3)[0];
    const Vec3 p{0.1f, 0.61f, 0.0f};
    EXPECT_NEAR(carried_point(it, p).x - p.x, kBoxSpeed * 0.01f, 1e-6f);
    box.motion = ColliderMotion{};
    f.set({box}, make_collider_set({box}), 10, 0.1);
    const Vec3 q = carried_point(f.items(3)[0], p);
    EXPECT_TRUE(q.x == p.x && q.y == p.y && q.z == p.z);
}

// A cloth resting on a box that slides at constant velocity is carried by friction: after half
// a second its mean horizontal velocity is the box's (within 5 %), and it is still on the box.
// With friction toward the substep's start instead of the surface's motion it stays behind
// (mean velocity near 0) and falls off.
TEST(MovingColliders, FrictionCarriesClothOnASlidingBox) {
    for (const char* backend : {"serial", "omp"})
        for (SolveMode mode : test::kAllModes) {
            auto s = test::sim(flat_cloth(8, 0.07f, 0.61f), backend, mode, 2, carry_params());
            ASSERT_TRUE(s->step(30).ok());
            const ParticleState st = s->solver().get_state();
            const Vec3 v = mean_of(st.v), x = mean_of(st.x);
            const std::string what = std::string(backend) + " " + to_string(mode);
            EXPECT_NEAR(v.x, kBoxSpeed, 0.05f * kBoxSpeed) << what;
            EXPECT_NEAR(v.z, 0.0f, 0.01f) << what;
            EXPECT_NEAR(x.x, kBoxSpeed * 0.5f, 0.03f) << what << ": the cloth kept up with the box";
            EXPECT_GT(x.y, 0.59f) << what << ": still on the box";
        }
}

// A cloth held at one edge by a bar that rises 0.5 m: the held particles are exactly where the
// bar's frame puts them at every frame's end, and the cloth rises with the bar: its mean height
// is 0.5 m above that of the same cloth hanging from the bar kept still.
TEST(MovingColliders, AttachedClothFollowsTheBar) {
    const SimParams p = lift_params();
    const ClothModel model = flat_cloth(12, 0.05f, 1.0f);
    const std::vector<ColliderAttachment> held = collider_attachments(p.colliders, model.start_positions());
    ASSERT_EQ(held.size(), 13u);  // the row at z = -0.3
    SimParams still = p;
    still.colliders[0].motion.keys.resize(1);
    auto ref = test::sim(model, "serial", SolveMode::Hybrid, 1, still);
    ASSERT_TRUE(ref->step(80).ok());
    const float still_y = mean_of(ref->positions()).y;
    for (const char* backend : {"serial", "omp"}) {
        auto s = test::sim(model, backend, SolveMode::Hybrid, 2, p);
        for (int frame = 1; frame <= 80; ++frame) {
            ASSERT_TRUE(s->step(1).ok());
            if (frame % 20 != 0) continue;
            // The frame's last substep ends at t0 + substeps * dt (collider_frames.cpp's sum).
            const double t = (frame - 1) * static_cast<double>(p.frame_dt) +
                             p.substeps * (p.frame_dt / static_cast<double>(p.substeps));
            const ColliderItem it = posed_item(p.colliders[0], collider_pose(p.colliders[0], t));
            const std::vector<Vec3> x = s->positions();
            for (const ColliderAttachment& a : held) {
                const Vec3 want = attached_position(it, a.local);
                EXPECT_TRUE(x[a.particle].x == want.x && x[a.particle].y == want.y && x[a.particle].z == want.z)
                    << backend << " frame " << frame << " particle " << a.particle;
                EXPECT_EQ(s->state().inv_mass[a.particle], 0.0f);
            }
        }
        EXPECT_NEAR(mean_of(s->positions()).y - still_y, kLiftTop - 1.0f, 0.1f) << backend;
    }
}

// serial == omp on 1, 2 and 4 threads, bit for bit, with every kind of motion and a held edge.
TEST(MovingColliders, SerialEqualsOmpForAnyThreadCount) {
    const SimParams p = mixed_params();
    for (SolveMode mode : test::kAllModes) {
        auto ref = test::sim(flat_cloth(10, 0.06f, 0.62f), "serial", mode, 1, p);
        ASSERT_TRUE(ref->step(25).ok());
        const uint64_t want = state_hash(ref->positions());
        EXPECT_NE(want, state_hash(flat_cloth(10, 0.06f, 0.62f).positions));
        for (int threads : {1, 2, 4}) {
            auto omp = test::sim(flat_cloth(10, 0.06f, 0.62f), "omp", mode, threads, p);
            ASSERT_TRUE(omp->step(25).ok());
            EXPECT_EQ(state_hash(omp->positions()), want) << to_string(mode) << " omp " << threads;
            EXPECT_EQ(state_hash(omp->solver().get_state().v), state_hash(ref->solver().get_state().v));
        }
    }
}

// Stepping frame by frame or many frames in one step() call gives the same bits (the solver's
// clock moves on by itself), and a reset starts the motion over.
TEST(MovingColliders, ClockIsTheFrameCount) {
    const SimParams p = mixed_params();
    auto a = test::sim(flat_cloth(10, 0.06f, 0.62f), "serial", SolveMode::Coloring, 1, p);
    auto b = test::sim(flat_cloth(10, 0.06f, 0.62f), "serial", SolveMode::Coloring, 1, p);
    ASSERT_TRUE(a->step(30).ok());
    for (int f = 0; f < 30; ++f) ASSERT_TRUE(b->step(1).ok());
    EXPECT_EQ(state_hash(a->positions()), state_hash(b->positions()));
    b->solver().step(30);  // straight to the solver: 30 more frames on its own clock
    ASSERT_TRUE(a->step(30).ok());
    EXPECT_EQ(state_hash(a->positions()), state_hash(b->positions()));
    a->reset();
    ASSERT_TRUE(a->step(30).ok());
    auto c = test::sim(flat_cloth(10, 0.06f, 0.62f), "serial", SolveMode::Coloring, 1, p);
    ASSERT_TRUE(c->step(30).ok());
    EXPECT_EQ(state_hash(a->positions()), state_hash(c->positions()));
}

std::string scene_error(const std::string& collider) {
    Result<SceneDesc> r = parse_scene_file("{\"colliders\": [" + collider + "]}");
    return r.ok() ? "" : r.error();
}

TEST(MovingColliders, BadMotionKeysAreRefused) {
    const std::string box = R"({"type": "box", )";
    EXPECT_NE(scene_error(box + R"("motion": {"keys": [{"time": 1, "center": [0,0,0]}, {"time": 0.5, "center": [0,0,0]}]}})")
                  .find("motion key 2: the times must ascend"),
              std::string::npos);
    EXPECT_NE(scene_error(box + R"("motion": {"velocity": [1,0,0], "keys": []}})").find("either"), std::string::npos);
    EXPECT_NE(scene_error(box + R"("motion": {"velocty": [1,0,0]}})").find("unknown field 'velocty'"), std::string::npos);
    EXPECT_NE(scene_error(box + R"("motion": {"velocity": [1,0]}})").find("velocity: must be [x, y, z]"),
              std::string::npos);
    EXPECT_NE(scene_error(box + R"("motion": {"keys": [{"time": 0}]}})").find("\"center\""), std::string::npos);
    EXPECT_NE(scene_error(box + R"("motion": {"keys": [{"time": -1, "center": [0,0,0]}]}})").find(">= 0"),
              std::string::npos);
    EXPECT_NE(scene_error(box + R"("motion": {"keys": [{"time": 0, "center": [0,0,0]}], "interpolation": "cubic"}})")
                  .find("\"linear\" or \"smooth\""),
              std::string::npos);
    EXPECT_NE(scene_error(box + R"("attach": {"min": [0,0,0]}})").find("\"min\" and \"max\""), std::string::npos);
    EXPECT_NE(scene_error(box + R"("attach": {"min": [1,0,0], "max": [0,1,1]}})").find("at most its max"),
              std::string::npos);
    EXPECT_NE(scene_error(box + R"("attach": {"within": -1}})").find(">= 0"), std::string::npos);
    EXPECT_EQ(scene_error(box + R"("motion": {"velocity": [1,0,0]}, "attach": {"within": 0.01}})"), "");
}

// What a scene file says of motion and attachments is written back bit for bit.
TEST(MovingColliders, SceneFileRoundTrip) {
    SceneDesc d;
    d.params.colliders = mixed_params().colliders;
    d.params.colliders[0].attach.region = ColliderAttach::Region::Box;
    d.params.colliders[0].attach.min = Vec3{-0.1f, 0.2f, -0.3f};
    d.params.colliders[0].attach.max = Vec3{0.1f, 0.7f, 0.3f};
    Result<SceneDesc> back = parse_scene_file(write_scene_file(d));
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(write_scene_file(back.value()), write_scene_file(d));
    const std::vector<Collider>& c = back.value().params.colliders;
    ASSERT_EQ(c.size(), 3u);
    EXPECT_EQ(c[0].motion.kind, MotionKind::Velocity);
    EXPECT_EQ(c[0].motion.angular_velocity_deg.y, 40.0f);
    EXPECT_EQ(c[0].attach.region, ColliderAttach::Region::Box);
    EXPECT_EQ(c[0].attach.max.y, 0.7f);
    EXPECT_EQ(c[1].motion.kind, MotionKind::Keyframes);
    ASSERT_EQ(c[1].motion.keys.size(), 3u);
    EXPECT_EQ(c[1].motion.keys[2].rotation_deg.x, 10.0f);
    EXPECT_EQ(c[1].attach.within, 0.02f);
    EXPECT_EQ(c[2].motion.kind, MotionKind::None);
}

}  // namespace
}  // namespace drape
