#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "drape/metrics.h"
#include "test_helpers.h"

namespace drape {

// A cloth with an irregular coloring (shuffled constraints: 14 colors of uneven size), draped
// long enough to be in contact with the sphere. Hybrid runs at a 5 % threshold, so its plan
// mixes a Jacobi tail with colored passes.
static ClothModel scene() {
    ClothModel m = test::grid(30, 30);
    std::mt19937 rng(42);
    std::shuffle(m.constraints.begin(), m.constraints.end(), rng);
    return m;
}

static uint64_t run_hash(const std::string& backend, SolveMode mode, int threads, int frames = 40) {
    auto s = test::sim(scene(), backend, mode, threads, SimParams{}, 0.05f);
    bool mixed = false;
    for (const Pass& p : s->plan().passes) mixed |= mode == SolveMode::Hybrid && !p.independent;
    EXPECT_EQ(mixed, mode == SolveMode::Hybrid);
    EXPECT_TRUE(s->step(frames).ok());
    return state_hash(s->positions());
}

TEST(Determinism, SameHashAcrossRunsAndThreadCounts) {
    for (SolveMode mode : test::kAllModes) {
        SCOPED_TRACE(to_string(mode));
        const uint64_t ref = run_hash("serial", mode, 1);
        EXPECT_EQ(run_hash("serial", mode, 1), ref);  // run to run
        for (int threads : {1, 2, 4}) EXPECT_EQ(run_hash("omp", mode, threads), ref) << threads << " threads";
    }
}

TEST(Determinism, NormalsAgreeBitwiseAcrossBackends) {
    auto a = test::sim(scene(), "serial", SolveMode::Hybrid);
    auto b = test::sim(scene(), "omp", SolveMode::Hybrid, 3);
    ASSERT_TRUE(a->step(10).ok());
    ASSERT_TRUE(b->step(10).ok());
    std::vector<Vec3> na, nb;
    a->solver().get_normals(na);
    b->solver().get_normals(nb);
    EXPECT_EQ(state_hash(na), state_hash(nb));
    for (const Vec3& n : na) EXPECT_NEAR(length(n), 1.0f, 1e-5f);
}

TEST(Determinism, HashChangesWhenTheStateDoes) {
    EXPECT_NE(run_hash("omp", SolveMode::Coloring, 2, 10), run_hash("omp", SolveMode::Coloring, 2, 11));
    // Before contact (frame ~12) the cloth falls rigidly and every mode agrees; after it, not.
    EXPECT_NE(run_hash("omp", SolveMode::Coloring, 2, 30), run_hash("omp", SolveMode::Jacobi, 2, 30));
}

}  // namespace drape
