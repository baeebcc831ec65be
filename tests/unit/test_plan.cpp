#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "drape/plan.h"
#include "test_helpers.h"

namespace drape {

static ClothModel shuffled_grid(int n, unsigned seed) {
    ClothModel m = test::grid(n, n);
    std::mt19937 rng(seed);
    std::shuffle(m.constraints.begin(), m.constraints.end(), rng);
    return m;
}

TEST(Plan, EveryModeIsAValidPartition) {
    for (const ClothModel& m : {test::grid(12, 9), shuffled_grid(20, 3)}) {
        Coloring c = color_constraints(m);
        for (SolveMode mode : test::kAllModes)
            for (float frac : {0.0f, 0.01f, 0.05f, 0.2f, 1.0f}) {
                PassPlan p = make_plan(m, c, mode, frac);
                EXPECT_EQ(check_plan(m, p), "") << to_string(mode) << " " << frac;
            }
    }
}

TEST(Plan, JacobiIsOneDependentPass) {
    ClothModel m = test::grid(8, 8);
    PassPlan p = make_plan(m, color_constraints(m), SolveMode::Jacobi, 0.0f);
    ASSERT_EQ(p.passes.size(), 1u);
    EXPECT_FALSE(p.passes[0].independent);
    EXPECT_EQ(p.passes[0].size(), m.num_constraints());
}

TEST(Plan, ColoringHasOnePassPerColor) {
    ClothModel m = shuffled_grid(30, 5);
    Coloring c = color_constraints(m);
    PassPlan p = make_plan(m, c, SolveMode::Coloring, 0.0f);
    EXPECT_EQ(static_cast<int>(p.passes.size()), c.num_colors);
    for (const Pass& pass : p.passes) EXPECT_TRUE(pass.independent);
}

TEST(Plan, HybridMergesTheSmallColorsIntoOneJacobiPass) {
    ClothModel m = shuffled_grid(40, 11);
    std::vector<int> ids(m.constraints.size());
    std::iota(ids.begin(), ids.end(), 0);
    Coloring c = greedy_color(m, ids);  // the plain greedy result, with its tail
    const float frac = 0.05f;
    PassPlan p = make_plan(m, c, SolveMode::Hybrid, frac);
    int small_colors = 0;
    long long small_total = 0;
    for (int s : c.sizes())
        if (s < frac * m.num_constraints()) { ++small_colors; small_total += s; }
    ASSERT_GT(small_colors, 1) << "the shuffled grid should have a tail";
    int jacobi = 0;
    for (const Pass& pass : p.passes) {
        if (pass.independent) {
            EXPECT_GE(pass.size(), frac * m.num_constraints());
        } else {
            ++jacobi;
            EXPECT_EQ(pass.size(), small_total);
        }
    }
    EXPECT_EQ(jacobi, 1);
    EXPECT_EQ(static_cast<int>(p.passes.size()), c.num_colors - small_colors + 1);
    // Fraction 0 keeps every color; fraction 1 sends everything to Jacobi.
    EXPECT_EQ(static_cast<int>(make_plan(m, c, SolveMode::Hybrid, 0.0f).passes.size()), c.num_colors);
    EXPECT_EQ(make_plan(m, c, SolveMode::Hybrid, 1.0f).passes.size(), 1u);
}

TEST(Plan, SeedSplitColorsStretchAndJacobisTheRest) {
    ClothModel m = test::grid(10, 10);
    PassPlan p = make_plan(m, color_constraints(m), SolveMode::SeedSplit, 0.0f);
    ASSERT_EQ(p.passes.size(), 5u);  // 4 stretch colors + 1 Jacobi pass
    for (const Pass& pass : p.passes)
        for (int k = pass.begin; k < pass.end; ++k)
            EXPECT_EQ(pass.independent, p.constraints[k].type == ConstraintType::Stretch);
}

TEST(Plan, JacobiAdjacencyListsEachIncidenceOnceAscending) {
    ClothModel m = shuffled_grid(10, 2);
    PassPlan p = make_plan(m, color_constraints(m), SolveMode::Hybrid, 0.05f);
    for (const Pass& pass : p.passes) {
        if (pass.independent) continue;
        const Csr& adj = p.adjacency[pass.adjacency];
        EXPECT_EQ(static_cast<int>(adj.entries.size()), 2 * pass.size());
        for (int i = 0; i < m.num_particles(); ++i)
            for (int e = adj.offsets[i]; e < adj.offsets[i + 1]; ++e) {
                if (e > adj.offsets[i]) {
                    EXPECT_LT(adj.entries[e - 1], adj.entries[e]);
                }
                const int k = adj.entries[e] >> 1;
                EXPECT_GE(k, pass.begin);
                EXPECT_LT(k, pass.end);
                EXPECT_EQ((adj.entries[e] & 1) ? p.constraints[k].b : p.constraints[k].a, i);
            }
    }
}

TEST(Plan, RefusesAPartialColoring) {
    ClothModel m = test::grid(4, 4);
    std::vector<int> some = {0, 1, 2};
    Coloring partial = greedy_color(m, some);  // the rest are -1
    EXPECT_THROW(make_plan(m, partial, SolveMode::Coloring, 0.0f), std::invalid_argument);
    EXPECT_NO_THROW(make_plan(m, partial, SolveMode::Jacobi, 0.0f));
}

TEST(Plan, ParsesModeNames) {
    EXPECT_EQ(parse_mode("jacobi").value(), SolveMode::Jacobi);
    EXPECT_EQ(parse_mode("seed").value(), SolveMode::SeedSplit);
    EXPECT_FALSE(parse_mode("gauss").ok());
    EXPECT_EQ(parse_mode("auto").value(), SolveMode::Auto);
    EXPECT_NE(parse_mode("gauss").error().find("auto"), std::string::npos);  // named among the choices
}

// Auto stands for the backend's mode: tiled on cuda, hybrid on the CPU; a mode named stays.
TEST(Plan, AutoIsTiledOnCudaAndHybridOnTheCpu) {
    EXPECT_EQ(resolve_mode(SolveMode::Auto, "cuda"), SolveMode::Tiled);
    EXPECT_EQ(resolve_mode(SolveMode::Auto, "omp"), SolveMode::Hybrid);
    EXPECT_EQ(resolve_mode(SolveMode::Auto, "serial"), SolveMode::Hybrid);
    for (SolveMode m : solve_modes()) {
        EXPECT_NE(m, SolveMode::Auto);  // panels and benches list real modes only
        EXPECT_EQ(resolve_mode(m, "cuda"), m);
        EXPECT_EQ(resolve_mode(m, "serial"), m);
    }
    const ClothModel m = test::grid(4, 4);
    EXPECT_THROW(make_plan(m, color_constraints(m), SolveMode::Auto, 0.0f), std::invalid_argument);
}

}  // namespace drape
