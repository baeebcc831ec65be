// The vector kernels against the scalar formulas of constraint_math.h, bit for bit, on every
// SIMD target this CPU can run (AVX-512, AVX2, SSE4, ..., the 1-lane fallback), with the
// awkward cases in every lane position: pinned particles, two pinned ends, coincident
// particles, sphere and ground contact, range ends that do not fill a vector.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "cpu/cpu_kernels.h"
#include "drape/params.h"

namespace drape {
namespace {

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// Runs `body` once per target with the kernels forced to it, then restores the default.
template <class F>
void for_each_target(F body) {
    const std::vector<int64_t> targets = cpu::simd_targets_here();
    ASSERT_FALSE(targets.empty());
    for (int64_t t : targets) {
        cpu::force_simd_target(t);
        SCOPED_TRACE(cpu::simd_target() + " (" + std::to_string(cpu::simd_lanes()) + " lanes)");
        body();
    }
    cpu::force_simd_target(0);
}

struct Particles {
    std::vector<Vec3> x, v, prev;
    std::vector<float> w, xw, v4, p4;
    void pack() {
        xw.assign(4 * x.size(), 0.0f);
        v4.assign(4 * x.size(), 0.0f);
        p4.assign(4 * x.size(), 0.0f);
        for (size_t i = 0; i < x.size(); ++i) {
            const int k = static_cast<int>(i);
            cpu::set3(xw.data(), k, x[i]);
            xw[4 * i + 3] = w[i];
            cpu::set3(v4.data(), k, v[i]);
            cpu::set3(p4.data(), k, prev[i]);
        }
    }
    static std::vector<Vec3> unpack(const std::vector<float>& a) {
        std::vector<Vec3> out(a.size() / 4);
        for (size_t i = 0; i < out.size(); ++i) out[i] = cpu::get3(a.data(), static_cast<int>(i));
        return out;
    }
    std::vector<Vec3> unpacked() const { return unpack(xw); }
    cpu::ParticleArrays arrays() { return {xw.data(), v4.data(), p4.data(), w.data()}; }
};

// Particles around the default sphere and the ground: some inside the sphere, some below the
// ground, some at its centre, some pinned.
Particles scene_particles(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const SimParams p;
    Particles s;
    for (int i = 0; i < n; ++i) {
        Vec3 x{u(rng), p.sphere_center.y + u(rng) * 0.7f, u(rng)};
        if (i % 7 == 3) x = Vec3{u(rng), 0.001f * u(rng), u(rng)};  // at the ground
        if (i % 11 == 5) x = p.sphere_center;                       // at the centre
        s.x.push_back(x);
        s.prev.push_back(Vec3{x.x + 0.01f * u(rng), x.y + 0.01f * u(rng), x.z});
        s.v.push_back(Vec3{u(rng), 3.0f * u(rng), u(rng)});
        s.w.push_back(i % 5 == 0 ? 0.0f : 1.0f + u(rng) * 0.5f);
    }
    s.pack();
    return s;
}

TEST(CpuKernels, IntegrateAndVelocityMatchTheFormulas) {
    SimParams params;
    params.friction = 0.3f;
    const SubstepConsts c = make_substep_consts(params);
    for (bool fold : {false, true}) {
        for_each_target([&] {
            // Ranges that start and end off a vector boundary.
            for (int begin : {0, 3}) {
                Particles ref = scene_particles(203, 7), got = ref;
                const int end = 203 - begin;
                for (int i = begin; i < end; ++i) {
                    if (fold) ref.v[i] = finish_substep(c, ref.w[i], ref.x[i], ref.prev[i]);
                    integrate_particle(c, ref.w[i], ref.x[i], ref.v[i], ref.prev[i]);
                }
                cpu::integrate(c, got.arrays(), begin, end, fold);
                EXPECT_TRUE(same_bits(got.unpacked(), ref.x)) << "x, fold " << fold << " begin " << begin;
                EXPECT_TRUE(same_bits(Particles::unpack(got.v4), ref.v)) << "v, fold " << fold << " begin " << begin;
                EXPECT_TRUE(same_bits(Particles::unpack(got.p4), ref.prev)) << "prev, fold " << fold << " begin " << begin;
                // The end of a substep from the scene itself (particles inside the sphere and
                // below the ground go back onto them).
                ref = scene_particles(203, 7);
                got = ref;
                for (int i = begin; i < end; ++i) ref.v[i] = finish_substep(c, ref.w[i], ref.x[i], ref.prev[i]);
                cpu::velocity(c, got.arrays(), begin, end);
                EXPECT_TRUE(same_bits(Particles::unpack(got.v4), ref.v)) << "velocity, begin " << begin;
                EXPECT_TRUE(same_bits(got.unpacked(), ref.x)) << "surfaces, begin " << begin;
            }
        });
    }
}

TEST(CpuKernels, TheSceneCoversEveryBranch) {
    // The scene above must reach every case the kernels select between, or the bitwise
    // comparisons would prove less than they claim.
    SimParams params;
    const SubstepConsts c = make_substep_consts(params);
    Particles s = scene_particles(203, 7);
    int pinned = 0, sphere = 0, ground = 0, inside = 0, below = 0;
    for (size_t i = 0; i < s.x.size(); ++i) {
        if (s.w[i] == 0.0f) { ++pinned; continue; }
        Vec3 v = s.v[i] + c.gravity_dt;
        Vec3 x = s.x[i] + v * c.dt;
        if (length(x - c.sphere_center) < c.sphere_reach) ++sphere;
        if (x.y < c.ground_y) ++ground;
        const float r = length(s.x[i] - c.sphere_center);  // finish_substep's surfaces
        if (r < c.sphere_radius && r > kMinConstraintLength) ++inside;
        if (s.x[i].y < 0.0f) ++below;
    }
    EXPECT_GT(pinned, 0);
    EXPECT_GT(sphere, 0);
    EXPECT_GT(ground, 0);
    EXPECT_GT(inside, 0);
    EXPECT_GT(below, 0);
}

// Constraints of one "color" (every particle used at most once) over `s`, with coincident
// pairs (zero length) and pairs of pinned particles (w_a + w_b + alpha = 0 with alpha 0).
struct ConstraintSet {
    std::vector<int32_t> a, b;
    std::vector<float> rest, alpha;
    cpu::ConstraintArrays arrays() const { return {a.data(), b.data(), rest.data(), alpha.data()}; }
};

ConstraintSet color_of(Particles& s, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<int32_t> ids(s.x.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int32_t>(i);
    std::shuffle(ids.begin(), ids.end(), rng);
    ConstraintSet k;
    for (size_t i = 0; i + 1 < ids.size(); i += 2) {
        const int32_t a = ids[i], b = ids[i + 1];
        const size_t c = k.a.size();
        if (c % 9 == 4) s.x[b] = s.x[a];  // coincident: skipped
        if (c % 13 == 6) s.w[a] = s.w[b] = 0.0f;  // both pinned
        k.a.push_back(a);
        k.b.push_back(b);
        k.rest.push_back(0.1f + 0.01f * static_cast<float>(c % 17));
        k.alpha.push_back(c % 13 == 6 ? 0.0f : (c % 3 == 0 ? 0.0f : 1e-3f * static_cast<float>(c % 5)));
    }
    s.pack();
    return k;
}

TEST(CpuKernels, ColoredPassMatchesTheSerialLoop) {
    for_each_target([&] {
        for (int begin : {0, 5}) {
            Particles ref = scene_particles(401, 11);
            const ConstraintSet k = color_of(ref, 3);
            Particles got = ref;
            const int end = static_cast<int>(k.a.size()) - begin;
            for (int c = begin; c < end; ++c) {
                const int a = k.a[c], b = k.b[c];
                const Vec3 g = distance_correction(ref.x[a], ref.x[b], ref.w[a], ref.w[b], k.rest[c], k.alpha[c]);
                ref.x[a] += ref.w[a] * g;
                ref.x[b] -= ref.w[b] * g;
            }
            cpu::solve_colored(k.arrays(), got.xw.data(), begin, end);
            EXPECT_TRUE(same_bits(got.unpacked(), ref.x)) << "begin " << begin;
            for (size_t i = 0; i < ref.w.size(); ++i) EXPECT_EQ(got.xw[4 * i + 3], ref.w[i]);  // w untouched
        }
    });
}

TEST(CpuKernels, JacobiTermsRatesAndGatherMatchTheFormulas) {
    for_each_target([&] {
        Particles s = scene_particles(300, 5);
        // Shared particles are allowed in a Jacobi pass: constraints over random pairs.
        std::mt19937 rng(9);
        std::uniform_int_distribution<int> pick(0, 299);
        ConstraintSet k;
        for (int c = 0; c < 517; ++c) {
            int a = pick(rng), b = pick(rng);
            if (a == b) b = (b + 1) % 300;
            if (c % 37 == 5) s.x[b] = s.x[a];  // coincident: a zero term
            k.a.push_back(a);
            k.b.push_back(b);
            k.rest.push_back(0.2f);
            k.alpha.push_back(c % 2 ? 0.0f : 1e-4f);
        }
        s.pack();
        const int m = static_cast<int>(k.a.size());
        std::vector<JacobiTerm> ref(m), got(m);
        for (int c = 0; c < m; ++c)
            ref[c] = jacobi_term(s.x[k.a[c]], s.x[k.b[c]], s.w[k.a[c]], s.w[k.b[c]], k.rest[c], k.alpha[c]);
        cpu::jacobi_terms(k.arrays(), s.xw.data(), got.data(), 0, m);
        EXPECT_EQ(std::memcmp(got.data(), ref.data(), m * sizeof(JacobiTerm)), 0);

        // Rates and the gather, against the serial backend's scatter in constraint order.
        Csr adj;
        adj.offsets.assign(301, 0);
        for (int c = 0; c < m; ++c) {
            ++adj.offsets[k.a[c] + 1];
            ++adj.offsets[k.b[c] + 1];
        }
        for (int i = 0; i < 300; ++i) adj.offsets[i + 1] += adj.offsets[i];
        adj.entries.resize(adj.offsets[300]);
        std::vector<int32_t> fill(adj.offsets.begin(), adj.offsets.end() - 1);
        for (int c = 0; c < m; ++c) {
            adj.entries[fill[k.a[c]]++] = 2 * c;
            adj.entries[fill[k.b[c]]++] = 2 * c + 1;
        }
        const SubstepConsts consts = make_substep_consts(SimParams{});
        std::vector<JacobiGram> grams(300);
        for (int c = 0; c < m; ++c) {
            gram_add(grams[k.a[c]], ref[c].n);
            gram_add(grams[k.b[c]], ref[c].n);
        }
        std::vector<float> rate_ref(300), rate(300);
        for (int i = 0; i < 300; ++i) rate_ref[i] = jacobi_rate(grams[i], consts.jacobi_scale);
        cpu::jacobi_rates(consts, adj, got.data(), rate.data(), 0, 300);
        EXPECT_EQ(std::memcmp(rate.data(), rate_ref.data(), sizeof(float) * 300), 0);
        std::vector<Vec3> move(300), x = s.x;
        for (int c = 0; c < m; ++c) {
            jacobi_scale_term(ref[c], jacobi_fraction(rate_ref[k.a[c]], rate_ref[k.b[c]]));
            jacobi_add(move[k.a[c]], ref[c], s.w[k.a[c]], false);
            jacobi_add(move[k.b[c]], ref[c], s.w[k.b[c]], true);
        }
        for (int i = 0; i < 300; ++i) x[i] += move[i];
        cpu::jacobi_fractions(k.arrays(), rate.data(), got.data(), 0, m);
        EXPECT_EQ(std::memcmp(got.data(), ref.data(), m * sizeof(JacobiTerm)), 0);
        cpu::jacobi_apply(adj, got.data(), s.w.data(), s.xw.data(), 0, 300);
        EXPECT_TRUE(same_bits(s.unpacked(), x));
    });
}

TEST(CpuKernels, EveryTargetIsReportedAndUsable) {
    const std::vector<int64_t> targets = cpu::simd_targets_here();
    for (int64_t t : targets) {
        cpu::force_simd_target(t);
        EXPECT_GE(cpu::simd_lanes(), 1);
        EXPECT_FALSE(cpu::simd_target().empty());
    }
    cpu::force_simd_target(0);
    // Forcing the last (the plainest) and restoring gives the best target back.
    const int best = cpu::simd_lanes();
    cpu::force_simd_target(targets.back());
    cpu::force_simd_target(0);
    EXPECT_EQ(cpu::simd_lanes(), best);
}

}  // namespace
}  // namespace drape
