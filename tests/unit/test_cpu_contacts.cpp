// The self-collision vector kernels (cpu/cpu_contacts.h) against the scalar formulas of
// common/self_collision_math.h, bit for bit, on every SIMD target this CPU can run: the
// solve on crowded, overflowing and empty lists with pinned particles and ranges that do not
// fill a vector, the candidate filter, and the displacement box.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "cpu/cpu_contacts.h"
#include "cpu/cpu_kernels.h"
#include "cpu_test_util.h"

namespace drape {
namespace {

using test::for_each_target;

bool same(Vec3 a, Vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// 45 particles in a 2.5 cm box (radius 5 mm: crowded, some lists overflow), 4-float arrays.
struct Cluster {
    int n = 45;
    SelfConsts s = make_self_consts(0.005f, 0.3f, 45, 1e-4f);  // the default lift: some pairs bounded
    std::vector<float> xw, p4, w;
    std::vector<int32_t> list, count;
    Cluster() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(0.0f, 0.025f), jitter(-0.002f, 0.002f);
        xw.assign(4 * n, 0.0f);
        p4.assign(4 * n, 0.0f);
        w.resize(n);
        for (int i = 0; i < n; ++i) {
            for (int a = 0; a < 3; ++a) {
                xw[4 * i + a] = u(rng);
                p4[4 * i + a] = xw[4 * i + a] + jitter(rng);
            }
            w[i] = i % 7 == 3 ? 0.0f : 1.0f + static_cast<float>(i % 3);
        }
        std::memcpy(&xw[4 * 5], &xw[4 * 6], 3 * sizeof(float));  // two coincident particles
        const int blocks = (n + cpu::kSelfListBlock - 1) / cpu::kSelfListBlock;
        list.assign(static_cast<size_t>(blocks) * cpu::kSelfListBlock * kSelfMaxNeighbours, 0);
        count.assign(n, 0);
        for (int i = 0; i < n; ++i) {
            if (i == 11) continue;  // an empty list
            for (int j = 0; j < n; ++j) {
                const Vec3 d = cpu::get3(xw.data(), i) - cpu::get3(xw.data(), j);
                if (j == i || !(dot(d, d) < s.query2)) continue;
                if (count[i] < kSelfMaxNeighbours) list[cpu::list_slot(i, count[i])] = j;
                ++count[i];
            }
        }
    }
};

TEST(CpuContacts, SelfSolveMatchesTheFormula) {
    const Cluster c;
    int overflowing = 0, touching = 0;
    for (int i = 0; i < c.n; ++i) overflowing += c.count[i] > kSelfMaxNeighbours;
    EXPECT_GT(overflowing, 0);
    for_each_target([&] {
        for (const auto& range : {std::pair<int, int>{0, c.n}, {3, c.n - 2}, {17, 18}}) {
            std::vector<float> out(4 * c.n, -1.0f);
            std::vector<int32_t> moved(c.n, -1);
            const cpu::SelfSolveArrays a{c.xw.data(), c.p4.data(), c.w.data(), c.list.data(), c.count.data()};
            const int m = cpu::self_solve(c.s, a, out.data(), moved.data(), range.first, range.second);
            std::vector<int32_t> expect_moved;
            for (int i = range.first; i < range.second; ++i) {
                const Vec3 want = self_contact_position(i, c.s, c.xw.data(), c.p4.data(), 4, c.w.data(), 1,
                                                        &c.list[cpu::list_slot(i, 0)], cpu::kSelfListBlock, c.count[i]);
                EXPECT_TRUE(same(cpu::get3(out.data(), i), want)) << "particle " << i;
                if (!same(want, cpu::get3(c.xw.data(), i))) expect_moved.push_back(i);
            }
            ASSERT_EQ(m, static_cast<int>(expect_moved.size()));
            for (int k = 0; k < m; ++k) EXPECT_EQ(moved[k], expect_moved[k]);
            touching += m;
        }
    });
    EXPECT_GT(touching, 0);
}

TEST(CpuContacts, NearCandidatesMatchTheDistanceTest) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.03f, 0.03f);
    const int count = 37, padded = 48;
    std::vector<float> c4(4 * (padded + cpu::kSelfListBlock), 0.0f);
    for (int k = 0; k < padded; ++k) {
        const int32_t j = k < count ? 100 + k : -1;
        for (int a = 0; a < 3; ++a) c4[4 * k + a] = k < count ? u(rng) : HUGE_VALF;
        std::memcpy(&c4[4 * k + 3], &j, sizeof j);
    }
    const Vec3 xi = cpu::get3(c4.data(), 9);  // candidate 9 is the particle itself (index 109)
    const float query2 = 0.02f * 0.02f;
    std::vector<int32_t> want;
    for (int k = 0; k < count; ++k) {
        const Vec3 d = xi - cpu::get3(c4.data(), k);
        if (cpu::candidate_particle(c4.data(), k) != 109 && dot(d, d) < query2) want.push_back(k);
    }
    ASSERT_GT(want.size(), 2u);
    for_each_target([&] {
        std::vector<int32_t> got(count + cpu::kSelfListBlock, -1);
        const int found = cpu::near_candidates(xi, 109, c4.data(), count, query2, got.data());
        got.resize(static_cast<size_t>(found));
        EXPECT_EQ(got, want);
    });
}

TEST(CpuContacts, DisplacementBoxMatchesGrowBox) {
    const Cluster c;
    for (const auto& range : {std::pair<int, int>{0, c.n}, {5, 6}, {1, c.n - 1}}) {
        DisplacementBox want;
        for (int i = range.first; i < range.second; ++i) grow_box(want, cpu::get3(c.xw.data(), i), cpu::get3(c.p4.data(), i));
        for_each_target([&] {
            DisplacementBox got;
            cpu::displacement_box(c.xw.data(), c.p4.data(), range.first, range.second, got);
            for (int k = 0; k < 6; ++k) EXPECT_EQ(got.k[k], want.k[k]) << k;
        });
    }
}

}  // namespace
}  // namespace drape
