// The vector kernels against the scalar formulas of constraint_math.h, bit for bit, on every
// SIMD target this CPU can run (AVX-512, AVX2, SSE4, ..., the 1-lane fallback), with the
// awkward cases in every lane position: pinned particles, two pinned ends, coincident
// particles, sphere and ground contact, range ends that do not fill a vector.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "cpu/cpu_kernels.h"
#include "drape/params.h"
#include "drape/plan.h"
#include "drape/scene.h"
#include "cpu_test_util.h"

namespace drape {
namespace {

using test::for_each_target;
using test::same_bits;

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
    ASSERT_EQ(c.num_integrate_colliders, 2);  // the scene's sphere, then its ground
    const IntegrateCollider& ball = c.integrate_colliders[0];
    const IntegrateCollider& plane = c.integrate_colliders[1];
    ASSERT_TRUE(is_sphere(ball));
    ASSERT_FALSE(is_sphere(plane));
    Particles s = scene_particles(203, 7);
    int pinned = 0, sphere = 0, ground = 0, inside = 0, below = 0;
    for (size_t i = 0; i < s.x.size(); ++i) {
        if (s.w[i] == 0.0f) { ++pinned; continue; }
        Vec3 v = s.v[i] + c.gravity_dt;
        Vec3 x = s.x[i] + v * c.dt;
        if (length(x - ball.center) < ball.reach) ++sphere;
        if (x.y < plane.reach) ++ground;
        const float r = length(s.x[i] - ball.center);  // finish_substep's surfaces
        if (r < ball.radius && r > kMinConstraintLength) ++inside;
        if (s.x[i].y < plane.center.y) ++below;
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
        // Every length of a range's last vector (tails padded with copies of their last lane).
        std::vector<std::pair<int, int>> ranges = {{0, 200}, {5, 195}};
        for (int len = 1; len <= 2 * cpu::simd_lanes() + 1; ++len) ranges.push_back({3, 3 + len});
        for (auto [begin, end] : ranges) {
            Particles ref = scene_particles(401, 11);
            const ConstraintSet k = color_of(ref, 3);
            Particles got = ref;
            for (int c = begin; c < end; ++c) {
                const int a = k.a[c], b = k.b[c];
                const Vec3 g = distance_correction(ref.x[a], ref.x[b], ref.w[a], ref.w[b], k.rest[c], k.alpha[c]);
                ref.x[a] += ref.w[a] * g;
                ref.x[b] -= ref.w[b] * g;
            }
            cpu::solve_colored(k.arrays(), got.xw.data(), begin, end);
            EXPECT_TRUE(same_bits(got.unpacked(), ref.x)) << "begin " << begin << " end " << end;
            for (size_t i = 0; i < ref.w.size(); ++i) EXPECT_EQ(got.xw[4 * i + 3], ref.w[i]);  // w untouched
        }
    });
}

// A Jacobi pass over `cons` (all of them, plan order), with compliances that give each type
// its own alpha (0 for stretch, so two pinned ends skip).
struct JacobiScene {
    std::vector<DistanceConstraint> cons;
    SubstepConsts consts;
};

SubstepConsts jacobi_consts() {
    SimParams p;
    p.compliance[1] = 1e-7f;
    p.compliance[2] = 4e-7f;
    return make_substep_consts(p);
}

void add_constraint(JacobiScene& j, Particles& s, int a, int b) {
    const int c = static_cast<int>(j.cons.size());
    if (c % 37 == 5) s.x[b] = s.x[a];  // coincident: a zero term
    DistanceConstraint con;
    con.a = a;
    con.b = b;
    con.rest = 0.05f + 0.01f * static_cast<float>(c % 7);
    con.type = static_cast<ConstraintType>(c % kNumConstraintTypes);
    j.cons.push_back(con);
}

// The adjacency of a Jacobi pass over constraints 0..m-1: entries 2c + side, ascending.
Csr adjacency_of(const std::vector<DistanceConstraint>& cons, int n) {
    Csr adj;
    adj.offsets.assign(n + 1, 0);
    for (const DistanceConstraint& con : cons) {
        ++adj.offsets[con.a + 1];
        ++adj.offsets[con.b + 1];
    }
    for (int i = 0; i < n; ++i) adj.offsets[i + 1] += adj.offsets[i];
    adj.entries.resize(adj.offsets[n]);
    std::vector<int32_t> fill(adj.offsets.begin(), adj.offsets.end() - 1);
    for (size_t c = 0; c < cons.size(); ++c) {
        adj.entries[fill[cons[c].a]++] = static_cast<int32_t>(2 * c);
        adj.entries[fill[cons[c].b]++] = static_cast<int32_t>(2 * c + 1);
    }
    return adj;
}

// Constraints over random pairs (shared particles are allowed in a Jacobi pass): rows of 0
// to ~10 entries (wide blocks with much padding, empty rows), partners anywhere; pinned
// pairs of every type among them.
JacobiScene random_pairs(Particles& s, int m, unsigned seed) {
    const int n = static_cast<int>(s.x.size());
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> pick(0, n - 1);
    JacobiScene j{{}, jacobi_consts()};
    for (int c = 0; c < m; ++c) {
        int a = pick(rng), b = pick(rng);
        if (a == b) b = (b + 1) % n;
        add_constraint(j, s, a, b);
    }
    s.pack();
    return j;
}

// A cloth-like lattice (w x h particles; right, down, both diagonals and the bending
// neighbours two over) in a shuffled order, plus pinned pairs and a hub joined to `hub`
// particles: wide blocks next to the hub's (rows in turn).
JacobiScene lattice(Particles& s, int w, int h, int hub, unsigned seed) {
    std::vector<std::pair<int, int>> pairs;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int i = y * w + x;
            if (x + 1 < w) pairs.push_back({i, i + 1});
            if (y + 1 < h) pairs.push_back({i, i + w});
            if (x + 1 < w && y + 1 < h) pairs.push_back({i, i + w + 1});
            if (x > 0 && y + 1 < h) pairs.push_back({i + w - 1, i});
            if (x + 2 < w) pairs.push_back({i + 2, i});
            if (y + 2 < h) pairs.push_back({i, i + 2 * w});
        }
    for (int i = 0; i + 5 < w * h; i += 35) pairs.push_back({i, i + 5});  // both pinned (i % 5 == 0)
    std::shuffle(pairs.begin(), pairs.end(), std::mt19937(seed));
    JacobiScene j{{}, jacobi_consts()};
    for (auto [a, b] : pairs) add_constraint(j, s, a, b);
    for (int k = 1; k <= hub; ++k) add_constraint(j, s, w * h / 2, (w * h / 2 + 7 * k) % (w * h));
    s.pack();
    return j;
}

// Where JacobiRows keeps entry k of particle i's row (cpu_kernels.h): its slot, and in a ring
// of terms the first float of its term with the distance between the term's floats.
struct SlotAt {
    int slot, term, comp;
};
SlotAt slot_at(const cpu::JacobiRows& r, const Csr& adj, int i, int k) {
    const int b = i / cpu::kJacobiBlock, lo = b * cpu::kJacobiBlock, st = r.start[b], mask = r.ring - 1;
    if (r.wide[b]) {
        const int s = st + k * cpu::kJacobiBlock + (i - lo);
        return {s, 4 * ((st + k * cpu::kJacobiBlock) & mask) + (i - lo), cpu::kJacobiBlock};
    }
    const int s = st + adj.offsets[i] - adj.offsets[lo] + k;
    return {s, 4 * (s & mask), 1};
}

// jacobi_strips of every range, then jacobi_sweep of each, first to last or last to first
// (as threads would, each with its own scratch, returned), on `s`.
std::vector<std::vector<float>> run_threads(const JacobiScene& j, const cpu::JacobiRows& rows, Particles& s,
                                            std::vector<float>& rate, const std::vector<int>& cuts, bool reverse) {
    const int ranges = static_cast<int>(cuts.size()) - 1;
    std::vector<std::vector<float>> scratch(ranges, std::vector<float>(cpu::jacobi_scratch_floats(rows), 1e30f));
    for (int t = 0; t < ranges; ++t)
        cpu::jacobi_strips(j.consts, rows, scratch[t].data(), s.xw.data(), rate.data(), cuts[t], cuts[t + 1]);
    for (int q = 0; q < ranges; ++q) {
        const int t = reverse ? ranges - 1 - q : q;
        cpu::jacobi_sweep(j.consts, rows, scratch[t].data(), rate.data(), s.w.data(), s.xw.data(), cuts[t],
                          cuts[t + 1]);
    }
    return scratch;
}

// A Jacobi pass against the serial backend's scatter in constraint order, bit for bit: the
// rates and positions of jacobi_pass and of the threads' split over several block ranges,
// and (ranges of one block each: every block a strip) every slot's term.
// The serial backend's Jacobi pass (its scatter in constraint order) on `start`: each
// constraint's term, each particle's rate and the positions after the move.
struct JacobiReference {
    std::vector<JacobiTerm> ref;
    std::vector<float> rate_ref;
    std::vector<Vec3> x;
};
JacobiReference jacobi_reference(const Particles& start, const JacobiScene& j) {
    const int n = static_cast<int>(start.x.size());
    const int m = static_cast<int>(j.cons.size());
    std::vector<JacobiTerm> ref(m);
    std::vector<JacobiGram> grams(n);
    for (int c = 0; c < m; ++c) {
        const DistanceConstraint& con = j.cons[c];
        ref[c] = jacobi_term(start.x[con.a], start.x[con.b], start.w[con.a], start.w[con.b], con.rest,
                             j.consts.alpha[static_cast<int>(con.type)]);
        gram_add(grams[con.a], ref[c].n);
        gram_add(grams[con.b], ref[c].n);
    }
    std::vector<float> rate_ref(n);
    for (int i = 0; i < n; ++i) rate_ref[i] = jacobi_rate(grams[i], j.consts.jacobi_scale);
    std::vector<Vec3> move(n), x = start.x;
    for (int c = 0; c < m; ++c) {
        const DistanceConstraint& con = j.cons[c];
        JacobiTerm t = ref[c];
        jacobi_scale_term(t, jacobi_fraction(rate_ref[con.a], rate_ref[con.b]));
        jacobi_add(move[con.a], t, start.w[con.a], false);
        jacobi_add(move[con.b], t, start.w[con.b], true);
    }
    for (int i = 0; i < n; ++i) x[i] += move[i];
    return {ref, rate_ref, x};
}

void check_jacobi(const Particles& start, const JacobiScene& j) {
    const int n = static_cast<int>(start.x.size());
    const JacobiReference reference = jacobi_reference(start, j);
    const std::vector<JacobiTerm>& ref = reference.ref;
    const std::vector<float>& rate_ref = reference.rate_ref;
    const std::vector<Vec3>& x = reference.x;
    const Csr adj = adjacency_of(j.cons, n);
    cpu::JacobiRows rows = cpu::make_jacobi_rows(adj, j.cons);
    const int blocks = static_cast<int>(rows.start.size());
    auto expect_ref = [&](const Particles& got, const std::vector<float>& rate, const std::string& what) {
        EXPECT_EQ(std::memcmp(rate.data(), rate_ref.data(), sizeof(float) * n), 0) << what << ": rates";
        EXPECT_TRUE(same_bits(got.unpacked(), x)) << what << ": positions (reach " << rows.reach << ")";
        for (int i = 0; i < n; ++i) ASSERT_EQ(got.xw[4 * i + 3], got.w[i]) << what;  // w untouched
    };
    {
        Particles s = start;
        std::vector<float> rate(n, -1.0f);
        cpu::jacobi_pass(j.consts, rows, rate.data(), s.w.data(), s.xw.data());
        expect_ref(s, rate, "one sweep");
    }
    std::vector<int> every(blocks + 1);
    for (int b = 0; b <= blocks; ++b) every[b] = b;
    const std::vector<std::vector<int>> splits = {
        {0, blocks}, {0, blocks / 2, blocks}, {0, 1, blocks / 3, blocks}, every};
    std::vector<std::vector<float>> scratch;
    for (const std::vector<int>& cuts : splits)
        for (bool reverse : {false, true}) {
            Particles s = start;
            std::vector<float> rate(n, -1.0f);
            scratch = run_threads(j, rows, s, rate, cuts, reverse);
            expect_ref(s, rate, std::to_string(cuts.size() - 1) + " ranges" + (reverse ? ", reversed" : ""));
        }
    if (rows.reach == 0) return;  // then no block is a strip
    // The terms of the last split (one block per range, each a strip: the head part of its
    // range's scratch): each seen from its slot's particle, at side a the constraint's own
    // term.
    int wrong_terms = 0;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < adj.offsets[i + 1] - adj.offsets[i]; ++k) {
            const SlotAt at = slot_at(rows, adj, i, k);
            const int e = adj.entries[adj.offsets[i] + k];
            const DistanceConstraint& con = j.cons[e >> 1];
            const int other = (e & 1) ? con.a : con.b;
            const JacobiTerm t = jacobi_term(start.x[i], start.x[other], start.w[i], start.w[other], con.rest,
                                             j.consts.alpha[static_cast<int>(con.type)]);
            if (!(e & 1)) wrong_terms += std::memcmp(&t, &ref[e >> 1], sizeof(JacobiTerm)) != 0;
            const float want[4] = {t.n.x, t.n.y, t.n.z, t.dlambda};
            const float* head = scratch[i / cpu::kJacobiBlock].data() + 4 * static_cast<size_t>(rows.ring);
            for (int q = 0; q < 4; ++q)
                wrong_terms += std::memcmp(&head[at.term + q * at.comp], &want[q], sizeof(float)) != 0;
        }
    EXPECT_EQ(wrong_terms, 0);
}

TEST(CpuKernels, JacobiPassMatchesTheFormulas) {
    for_each_target([&] {
        {
            SCOPED_TRACE("random pairs");
            Particles s = scene_particles(300, 5);
            const JacobiScene j = random_pairs(s, 517, 9);
            check_jacobi(s, j);
        }
        {
            SCOPED_TRACE("lattice with a hub");
            Particles s = scene_particles(23 * 17, 6);
            const JacobiScene j = lattice(s, 23, 17, 60, 4);
            check_jacobi(s, j);
        }
        {
            SCOPED_TRACE("lattice without a hub (reach 5 of 75 blocks: strips, rings)");
            Particles s = scene_particles(40 * 30, 8);
            const JacobiScene j = lattice(s, 40, 30, 0, 2);
            check_jacobi(s, j);
        }
    });
}

// A pass of few constraints over many particles (hybrid's tail) takes the sparse path: its
// rows alone, then +0 for every other particle, as the sweeps would; bit for bit the serial
// scatter's positions (a -0 coordinate of a particle outside the pass included) and its
// touched rows' rates, on one thread and split in parts as threads would (moves in reverse).
TEST(CpuKernels, SparseJacobiPassMatchesTheFormulas) {
    for_each_target([&] {
        const int n = 2000;
        Particles s = scene_particles(n, 3);
        s.x[n - 1].x = -0.0f;
        JacobiScene j = random_pairs(s, 60, 5);
        for (DistanceConstraint& con : j.cons)  // none at the -0 particle
            if (con.a == n - 1 || con.b == n - 1) con.a = con.b == 0 ? 1 : 0;
        const JacobiReference expected = jacobi_reference(s, j);
        const Csr adj = adjacency_of(j.cons, n);
        cpu::JacobiRows rows = cpu::make_jacobi_rows(adj, j.cons);
        ASSERT_TRUE(rows.sparse());
        ASSERT_EQ(adj.offsets[n], adj.offsets[n - 1]);  // the -0 particle is outside the pass
        const int t = static_cast<int>(rows.touched.size());
        for (int parts : {1, 3}) {
            Particles p = s;
            std::vector<float> rate(n, -1.0f);
            if (parts == 1) cpu::jacobi_pass(j.consts, rows, rate.data(), p.w.data(), p.xw.data());
            for (int k = 0; parts > 1 && k < parts; ++k) {
                const int first = t * k / parts, last = t * (k + 1) / parts;
                cpu::jacobi_sparse_terms(j.consts, rows, p.xw.data(), rate.data(), first, last);
            }
            for (int k = parts - 1; parts > 1 && k >= 0; --k) {
                const int first = n * k / parts, last = n * (k + 1) / parts;
                cpu::jacobi_sparse_moves(rows, rate.data(), p.w.data(), p.xw.data(), first, last);
            }
            EXPECT_TRUE(same_bits(p.unpacked(), expected.x)) << parts << " parts";
            for (int i : rows.touched) ASSERT_EQ(rate[i], expected.rate_ref[i]) << parts << " parts, particle " << i;
            EXPECT_FALSE(std::signbit(p.unpacked()[n - 1].x)) << "+0 added";
        }
    });
}

TEST(CpuKernels, JacobiScenesCoverEveryCase) {
    // The scenes above must reach both kinds of block, both kinds of skipped term, every type
    // and empty rows, or the bitwise comparisons would prove less than they claim; and the
    // slots hold what cpu_kernels.h says.
    Particles s = scene_particles(23 * 17, 6);
    const JacobiScene j = lattice(s, 23, 17, 60, 4);
    Particles r = scene_particles(300, 5);
    const JacobiScene loose = random_pairs(r, 517, 9);
    int coincident = 0, pinned_pair = 0, types[kNumConstraintTypes] = {};
    for (const JacobiScene* scene : {&j, &loose}) {
        const Particles& p = scene == &j ? s : r;
        for (const DistanceConstraint& con : scene->cons) {
            coincident += length(p.x[con.a] - p.x[con.b]) < kMinConstraintLength;
            pinned_pair += p.w[con.a] == 0.0f && p.w[con.b] == 0.0f && con.type == ConstraintType::Stretch;
            ++types[static_cast<int>(con.type)];
        }
    }
    EXPECT_GT(coincident, 2);
    EXPECT_GT(pinned_pair, 2);
    for (int t : types) EXPECT_GT(t, 10);

    const int n = 23 * 17;
    const Csr adj = adjacency_of(j.cons, n);
    const cpu::JacobiRows rows = cpu::make_jacobi_rows(adj, j.cons);
    int wide = 0, kept = 0, padding = 0;
    for (size_t b = 0; b < rows.start.size(); ++b) (rows.wide[b] ? wide : kept) += 1;
    for (int i = 0; i < n; ++i) {
        const int len = adj.offsets[i + 1] - adj.offsets[i];
        for (int k = 0; k < len; ++k) {
            const int e = adj.entries[adj.offsets[i] + k];
            const DistanceConstraint& con = j.cons[e >> 1];
            const int other = (e & 1) ? con.a : con.b;
            const int at = slot_at(rows, adj, i, k).slot;
            EXPECT_EQ(rows.slots[at], other * 16 + static_cast<int>(con.type) * 2 + (e & 1));
            EXPECT_EQ(rows.rest[at], con.rest);
        }
        const int b = i / cpu::kJacobiBlock, lo = b * cpu::kJacobiBlock;
        if (!rows.wide[b]) continue;
        int longest = 0;
        for (int q = lo; q < std::min(n, lo + cpu::kJacobiBlock); ++q)
            longest = std::max(longest, adj.offsets[q + 1] - adj.offsets[q]);
        for (int k = len; k < longest; ++k, ++padding)
            EXPECT_EQ(rows.slots[rows.start[b] + k * cpu::kJacobiBlock + (i - lo)], i * 16);
    }
    EXPECT_GT(wide, 10);
    EXPECT_GE(kept, 1);  // the hub's block
    EXPECT_GT(padding, 0);
    Particles q = scene_particles(40 * 30, 8);
    const JacobiScene plain = lattice(q, 40, 30, 0, 2);
    const cpu::JacobiRows ring_rows = cpu::make_jacobi_rows(adjacency_of(plain.cons, 40 * 30), plain.cons);
    EXPECT_LT(static_cast<size_t>(ring_rows.ring), ring_rows.slots.size() / 2);
    EXPECT_GT(ring_rows.reach, 0);
    EXPECT_LT(3 * ring_rows.reach, static_cast<int>(ring_rows.start.size()));  // each range of 3 has an inside
    const Csr loose_adj = adjacency_of(loose.cons, 300);
    int empty = 0;
    for (int i = 0; i < 300; ++i) empty += loose_adj.offsets[i + 1] == loose_adj.offsets[i];
    EXPECT_GT(empty, 0);
}

// A tiled pass of a grid with pins and coincident pairs: solve_tiled over all tiles and over
// the tiles one at a time last to first (as threads in any order would) against the serial
// loop over the pass's constraints.
TEST(CpuKernels, TiledPassMatchesTheSerialLoopInAnyTileOrder) {
    GridSpec g;
    g.nx = 37;
    g.ny = 29;
    ClothModel m = build_grid(g).take();
    const PassPlan plan = make_plan(m, color_constraints(m), SolveMode::Tiled, 0.0f, 8);
    ASSERT_EQ(plan.passes.size(), 3u);
    std::vector<int32_t> a, b;
    std::vector<float> rest, alpha;
    const SubstepConsts c = jacobi_consts();
    for (const DistanceConstraint& con : plan.constraints) {
        a.push_back(con.a);
        b.push_back(con.b);
        rest.push_back(con.rest);
        alpha.push_back(c.alpha[static_cast<int>(con.type)]);
    }
    const cpu::ConstraintArrays k{a.data(), b.data(), rest.data(), alpha.data()};
    for_each_target([&] {
        for (int p = 0; p < 3; ++p) {
            const Pass& pass = plan.passes.at(p);
            ASSERT_TRUE(pass.tiled());
            const Tiling& t = plan.tilings[pass.tiling];
            const cpu::TileArrays ta{t.tile_segments.data(), t.segment_begin.data(), t.particles.offsets.data(),
                                     t.particles.entries.data()};
            Particles ref = scene_particles(m.num_particles(), 5 + p);
            for (int i = 0; i + 1 < m.num_particles(); i += 23) ref.x[i + 1] = ref.x[i];  // coincident
            ref.pack();
            Particles in_order = ref, reversed = ref;
            for (int q = pass.begin; q < pass.end; ++q) {
                const Vec3 gq = distance_correction(ref.x[a[q]], ref.x[b[q]], ref.w[a[q]], ref.w[b[q]], rest[q], alpha[q]);
                ref.x[a[q]] += ref.w[a[q]] * gq;
                ref.x[b[q]] -= ref.w[b[q]] * gq;
            }
            cpu::solve_tiled(k, ta, in_order.xw.data(), 0, t.num_tiles());
            for (int tile = t.num_tiles() - 1; tile >= 0; --tile) cpu::solve_tiled(k, ta, reversed.xw.data(), tile, tile + 1);
            EXPECT_TRUE(same_bits(in_order.unpacked(), ref.x)) << "pass " << p;
            EXPECT_TRUE(same_bits(reversed.unpacked(), ref.x)) << "pass " << p << ", tiles last to first";
        }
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
