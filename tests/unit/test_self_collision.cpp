// Self-collision on the CPU backends: it keeps folds and stacked cloths apart, leaves a cloth
// that never meets itself bitwise untouched, and gives the same bits for any thread count.
#include <gtest/gtest.h>

#include <random>

#include "collision_scenes.h"
#include "drape/collision.h"
#include "drape/metrics.h"
#include "drape/simulation.h"
#include "oracle/reference_solver.h"
#include "test_helpers.h"

namespace drape {
namespace {

SimParams ground_only(bool self) {
    SimParams p;
    p.sphere = false;
    p.self_collision = self;
    return p;
}

struct Outcome {
    long long close = 0;  // pairs closer than one radius
    uint64_t hash = 0;
    bool finite = false;
};

Outcome run(const ClothModel& m, const SimParams& p, int frames, const std::string& backend = "omp",
            SolveMode mode = SolveMode::Hybrid, int threads = 0) {
    auto s = test::sim(m, backend, mode, threads, p);
    Outcome o;
    o.finite = s->step(frames).ok();
    const std::vector<Vec3> x = s->positions();
    const float r = effective_collision_radius(m, p.collision_radius);
    o.close = count_close_pairs(m, x, r, r);
    o.hash = state_hash(x);
    return o;
}

TEST(SelfCollision, IsOffByDefault) {
    const SimParams p;
    EXPECT_FALSE(p.self_collision);
    EXPECT_EQ(p.collision_radius, 0.0f);
    EXPECT_TRUE(p.colliders.empty());
}

TEST(SelfCollision, DefaultRadiusIsHalfTheSpacing) {
    EXPECT_FLOAT_EQ(effective_collision_radius(test::grid(10, 10), 0.0f), 0.005f);
    EXPECT_FLOAT_EQ(effective_collision_radius(test::grid(10, 10), 0.02f), 0.02f);
}

TEST(SelfCollision, KeepsAPileFromInterpenetrating) {
    const ClothModel m = scenes::standing_cloth(24, 1.0f / 24.0f, 0.05f);
    const Outcome off = run(m, scenes::pile_params(false), 150);
    const Outcome on = run(m, scenes::pile_params(true), 150);
    ASSERT_TRUE(off.finite && on.finite);
    EXPECT_GT(off.close, 300);           // without it the folds pass through each other
    EXPECT_LE(on.close * 20, off.close);  // with it, at most a twentieth of that
}

TEST(SelfCollision, KeepsTwoFallingClothsApart) {
    const ClothModel m = scenes::two_cloths(20, 1.0f / 20.0f, 0.3f, 0.5f);
    const Outcome off = run(m, ground_only(false), 120);
    const Outcome on = run(m, ground_only(true), 120);
    ASSERT_TRUE(off.finite && on.finite);
    EXPECT_GT(off.close, 100);  // flattened onto the ground, the two layers coincide
    EXPECT_LE(on.close * 20, off.close);
}

TEST(SelfCollision, LeavesAClothThatNeverMeetsItselfUntouched) {
    // A flat cloth falling flat onto the ground: its only close pairs are its own neighbours,
    // which the rest exclusion skips, so the result is bitwise the same as without it.
    const ClothModel m = test::grid(20, 20, 0.3f);
    EXPECT_EQ(run(m, ground_only(true), 60, "serial").hash, run(m, ground_only(false), 60, "serial").hash);
}

TEST(SelfCollision, SameBitsForAnyThreadCountAndRun) {
    const ClothModel m = scenes::standing_cloth(16, 1.0f / 16.0f, 0.05f);
    SimParams p = scenes::pile_params(true);
    p.colliders.push_back(box_collider(Vec3{0.1f, 0.1f, 0.0f}, Vec3{0.2f, 0.1f, 0.3f}, Vec3{0.0f, 30.0f, 0.0f}));
    p.colliders.push_back(capsule_collider(Vec3{-0.4f, 0.05f, -0.3f}, Vec3{-0.1f, 0.05f, 0.3f}, 0.05f));
    for (SolveMode mode : test::kAllModes) {
        SCOPED_TRACE(to_string(mode));
        const Outcome ref = run(m, p, 50, "serial", mode);
        ASSERT_TRUE(ref.finite);
        EXPECT_EQ(run(m, p, 50, "serial", mode).hash, ref.hash);
        for (int threads : {0, 1, 2, 3}) EXPECT_EQ(run(m, p, 50, "omp", mode, threads).hash, ref.hash) << threads;
        // The oracle's plain loops (contacts on Vec3 arrays) and the kernels (on their 4-float arrays).
        EXPECT_EQ(state_hash(reference_positions(m, p, mode, 50)), ref.hash) << "reference oracle";
    }
}

TEST(SelfCollision, CrowdedListsOverflowTheSameWayOnEveryThreadCount) {
    // 1000 loose particles crowded into a 10 cm box with a 1 cm radius: far more than
    // kSelfMaxNeighbours partners each, so the lists overflow; every thread count must still
    // give the same bits, and the crowd must spread. The model (the rest shape) has them a
    // metre apart, so no pair is a rest neighbour.
    ClothModel m;
    std::vector<Vec3> crowd;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.05f, 0.05f);
    for (int i = 0; i < 1000; ++i) {
        m.positions.push_back(Vec3{static_cast<float>(i % 40), 1.0f, static_cast<float>(i / 40)});
        m.inv_mass.push_back(1.0f);
        crowd.push_back(Vec3{u(rng), 1.0f + u(rng), u(rng)});
    }
    SimParams p = ground_only(true);
    p.collision_radius = 0.01f;
    p.gravity = Vec3{};
    uint64_t ref = 0;
    long long before = 0, after = 0;
    for (int threads : {0, 1, 2, 3}) {
        auto s = test::sim(m, threads == 0 ? "serial" : "omp", SolveMode::Jacobi, threads, p);
        s->solver().set_state(ParticleState{crowd, std::vector<Vec3>(crowd.size()), m.inv_mass, {}});
        before = count_close_pairs(m, s->positions(), 0.01f, 0.01f);
        ASSERT_TRUE(s->step(5).ok());
        after = count_close_pairs(m, s->positions(), 0.01f, 0.01f);
        if (threads == 0) ref = state_hash(s->positions());
        EXPECT_EQ(state_hash(s->positions()), ref) << threads << " threads";
    }
    EXPECT_LT(after * 2, before);
}

TEST(SelfCollision, PinnedParticlesAreNeverPushed) {
    ClothModel m = scenes::two_cloths(12, 1.0f / 12.0f, 0.3f, 0.4f);
    m.inv_mass[0] = 0.0f;
    const Vec3 pinned = m.positions[0];
    auto s = test::sim(m, "omp", SolveMode::Hybrid, 0, ground_only(true));
    ASSERT_TRUE(s->step(100).ok());
    const Vec3 now = s->positions()[0];
    EXPECT_EQ(now.x, pinned.x);
    EXPECT_EQ(now.y, pinned.y);
    EXPECT_EQ(now.z, pinned.z);
}

TEST(SelfCollision, RadiusIsRefusedWhenUnusable) {
    const ClothModel m = test::grid(10, 10);  // 0.1 m across
    for (float r : {-0.01f, std::nanf(""), INFINITY}) {
        SimParams p;
        p.collision_radius = r;
        auto s = Simulation::create(m, p, "serial", SolveMode::Hybrid);
        ASSERT_FALSE(s.ok()) << r;
        EXPECT_NE(s.error().find("collision radius"), std::string::npos) << s.error();
    }
    SimParams big;
    big.collision_radius = 0.5f;
    auto s = Simulation::create(m, big, "serial", SolveMode::Hybrid);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().find("larger than the cloth"), std::string::npos) << s.error();
    EXPECT_EQ(validate_collision_radius(m, 0.0f), "the collision radius must be a finite number > 0 (m)");
    EXPECT_EQ(validate_collision_radius(m, 0.05f), "");
}

TEST(SelfCollision, CountsOnlyPairsThatWereApartAtRest) {
    const ClothModel m = test::grid(4, 4);
    // At rest every pair is either a neighbour (excluded) or at least 1.4 spacings apart.
    EXPECT_EQ(count_close_pairs(m, m.positions, 0.005f, 0.0141f), 0);
    std::vector<Vec3> x = m.positions;
    x[24] = x[0];  // the far corner moved onto the first
    EXPECT_EQ(count_close_pairs(m, x, 0.005f, 0.001f), 1);
}

}  // namespace
}  // namespace drape

// The contact stage itself (solver/src/common): when the lists are rebuilt.
#include "common/host_contacts.h"

namespace drape {
namespace {

TEST(SelfCollisionLists, KeptWhileTheClothMovesAsAWholeRebuiltWhenItSpreads) {
    const ClothModel m = test::grid(10, 10);
    SimParams p;
    p.self_collision = true;
    HostContacts c;
    c.load(m, p);
    std::vector<Vec3> x = m.positions;
    const std::vector<Vec3> prev = x;
    for (int s = 0; s < 100; ++s) {  // 1 m down and sideways, all particles alike
        for (Vec3& q : x) q += Vec3{0.002f, -0.01f, 0.0f};
        c.apply(x.data(), prev.data(), m.inv_mass.data(), m.num_particles());
    }
    EXPECT_EQ(c.stats().rebuilds, 1);  // the first substep only
    const float margin = kSelfMargin * 2.0f * c.radius();
    x[5].y += 0.9f * margin;  // one particle: the displacements now spread 0.9 margins
    c.apply(x.data(), prev.data(), m.inv_mass.data(), m.num_particles());
    EXPECT_EQ(c.stats().rebuilds, 1);
    x[5].y += 0.2f * margin;  // 1.1 margins: a pair may have closed in unlisted
    c.apply(x.data(), prev.data(), m.inv_mass.data(), m.num_particles());
    EXPECT_EQ(c.stats().rebuilds, 2);
    c.invalidate();
    c.apply(x.data(), prev.data(), m.inv_mass.data(), m.num_particles());
    EXPECT_EQ(c.stats().rebuilds, 3);
}

TEST(SelfCollisionLists, OrderedKeysOrderLikeTheFloats) {
    const float v[] = {-INFINITY, -3.5f, -1e-30f, -0.0f, 0.0f, 1e-30f, 2.0f, 7e30f, INFINITY};
    for (size_t i = 0; i + 1 < sizeof v / sizeof v[0]; ++i) {
        EXPECT_LT(ordered_key(v[i]), ordered_key(v[i + 1])) << v[i] << " " << v[i + 1];
        EXPECT_EQ(std::signbit(from_ordered_key(ordered_key(v[i]))), std::signbit(v[i]));
        EXPECT_EQ(from_ordered_key(ordered_key(v[i])), v[i]);
    }
}

TEST(SelfCollisionLists, BucketsStayInTheTable) {
    const SelfConsts s = make_self_consts(0.005f, 0.0f, 1000, 0.0f);
    EXPECT_EQ(s.table, 2048u);
    for (int32_t c : {-1000000000, -7, -1, 0, 1, 3, 1000000000})
        EXPECT_LT(cell_bucket(c, -c, c / 2, s.table), s.table);
    EXPECT_EQ(cell_coord(1e30f, s.inv_cell), 1000000000);  // clamped, no overflow
    EXPECT_EQ(cell_coord(-1e30f, s.inv_cell), -1000000000);
}

}  // namespace
}  // namespace drape
