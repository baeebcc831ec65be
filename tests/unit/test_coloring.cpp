#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <numeric>
#include <random>

#include "drape/coloring.h"
#include "drape/model.h"
#include "test_helpers.h"

namespace drape {

// A random irregular graph: particles scattered, constraints between random nearby pairs.
static ClothModel random_graph(int particles, int constraints, unsigned seed) {
    ClothModel m;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < particles; ++i) {
        m.positions.push_back(Vec3{u(rng), 2.0f, u(rng)});
        m.inv_mass.push_back(1.0f);
    }
    std::uniform_int_distribution<int> pick(0, particles - 1), off(1, 12);
    while (static_cast<int>(m.constraints.size()) < constraints) {
        int a = pick(rng), b = (a + off(rng)) % particles;  // local-ish, uneven valence
        if (a == b) continue;
        m.constraints.push_back({a, b, length(m.positions[a] - m.positions[b]), ConstraintType::Stretch});
    }
    return m;
}

static std::vector<int> iota_ids(const ClothModel& m) {
    std::vector<int> ids(m.constraints.size());
    std::iota(ids.begin(), ids.end(), 0);
    return ids;
}

TEST(Coloring, NaturalGridOrderReachesTheLowerBound) {
    for (int n : {4, 10, 33, 100}) {
        ClothModel m = test::grid(n, n);
        Coloring c = greedy_color(m, iota_ids(m));
        EXPECT_EQ(check_coloring(m, c), "");
        EXPECT_EQ(c.num_colors, max_valence(m)) << n;  // margin 0: 12 colors
        Coloring best = color_constraints(m);
        EXPECT_EQ(best.num_colors, 12) << n;
        EXPECT_EQ(check_coloring(m, best), "");
    }
}

TEST(Coloring, ShuffledGridGivesALongTailThatRecoloringShrinks) {
    ClothModel m = test::grid(60, 60);
    std::vector<int> ids = iota_ids(m);
    std::mt19937 rng(7);
    std::shuffle(ids.begin(), ids.end(), rng);
    Coloring shuffled = greedy_color(m, ids);
    EXPECT_EQ(check_coloring(m, shuffled), "");
    EXPECT_GT(shuffled.num_colors, 12);  // greedy is not optimal in a bad order
    EXPECT_LE(shuffled.num_colors, 20);
    const std::vector<int> sizes = shuffled.sizes();
    EXPECT_LT(*std::min_element(sizes.begin(), sizes.end()) * 20,
              *std::max_element(sizes.begin(), sizes.end()));  // a small tail set
    // Reorder the model's constraints the same way and let color_constraints improve it.
    ClothModel shuffled_model = m;
    for (size_t k = 0; k < ids.size(); ++k) shuffled_model.constraints[k] = m.constraints[ids[k]];
    Coloring best = color_constraints(shuffled_model);
    EXPECT_EQ(check_coloring(shuffled_model, best), "");
    // Fewer colors, or as many with a tail no larger.
    EXPECT_LT(best.num_colors, shuffled.num_colors);  // recoloring removes colors (16 -> 14)
    std::cout << "shuffled 60x60 grid: greedy " << shuffled.num_colors << " colors (tail " << tail_size(shuffled, 12)
              << "), best " << best.num_colors << " (" << best.order << ", tail " << tail_size(best, 12) << ")\n";
}

TEST(Coloring, RandomIrregularGraphsAreValid) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        ClothModel m = random_graph(500, 3000, seed);
        Coloring c = color_constraints(m);
        EXPECT_EQ(check_coloring(m, c), "") << seed;
        EXPECT_GE(c.num_colors, max_valence(m));
        for (int col : c.color) EXPECT_GE(col, 0);
        Coloring natural = greedy_color(m, iota_ids(m));
        EXPECT_LE(c.num_colors, natural.num_colors);
    }
}

TEST(Coloring, SubsetLeavesOthersUncolored) {
    ClothModel m = test::grid(5, 5);
    std::vector<int> stretch;
    for (int k = 0; k < m.num_constraints(); ++k)
        if (m.constraints[k].type == ConstraintType::Stretch) stretch.push_back(k);
    Coloring c = color_constraints(m, stretch);
    EXPECT_EQ(c.num_colors, 4);
    for (int k = 0; k < m.num_constraints(); ++k)
        EXPECT_EQ(c.color[k] >= 0, m.constraints[k].type == ConstraintType::Stretch);
}

TEST(Coloring, CheckFindsAClash) {
    ClothModel m = test::grid(4, 4);
    Coloring c = color_constraints(m);
    // Put two constraints that share particle 0 into one color.
    int first = -1, second = -1;
    for (int k = 0; k < m.num_constraints(); ++k)
        if (m.constraints[k].a == 0 || m.constraints[k].b == 0) (first < 0 ? first : second) = k;
    ASSERT_GE(second, 0);
    c.color[second] = c.color[first];
    EXPECT_NE(check_coloring(m, c), "");
}

}  // namespace drape
