// The Jacobi pass of the CPU kernels (cpu_kernels.h: JacobiRows), compiled once per SIMD
// target like cpu_kernels.cpp and dispatched at run time; every vector expression mirrors
// common/constraint_math.h with the same operands in the same order. The rows' layout is
// built once per plan in jacobi_rows.cpp.

// Scalable-vector targets (SVE, RVV) have no fixed number of 128-bit blocks; arm64 runs NEON.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu/cpu_jacobi.cpp"
#include <algorithm>

#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "cpu/cpu_kernels.h"
#include "cpu/simd_inl.h"

HWY_BEFORE_NAMESPACE();
namespace drape::cpu {
namespace HWY_NAMESPACE {

// jacobi_rate on the six Gram sums of a vector of particles, in the formula's order.
HWY_INLINE VF rate_lanes(DF d, const VF* s, float omega) {
    const VF a = s[0], b = s[1], cc = s[2], xy = s[3], xz = s[4], yz = s[5];
    const VF q0 = hn::Add(hn::Add(hn::Mul(a, a), hn::Mul(xy, xy)), hn::Mul(xz, xz));
    const VF q1 = hn::Add(hn::Add(hn::Mul(xy, xy), hn::Mul(b, b)), hn::Mul(yz, yz));
    const VF q2 = hn::Add(hn::Add(hn::Mul(xz, xz), hn::Mul(yz, yz)), hn::Mul(cc, cc));
    const VF q3 = hn::Add(hn::Add(hn::Mul(a, xy), hn::Mul(xy, b)), hn::Mul(xz, yz));
    const VF q4 = hn::Add(hn::Add(hn::Mul(a, xz), hn::Mul(xy, yz)), hn::Mul(xz, cc));
    const VF q5 = hn::Add(hn::Add(hn::Mul(xy, xz), hn::Mul(b, yz)), hn::Mul(yz, cc));
    const VF off_diag = hn::Add(hn::Add(hn::Mul(q3, q3), hn::Mul(q4, q4)), hn::Mul(q5, q5));
    const VF tr4 = hn::Add(hn::Add(hn::Add(hn::Mul(q0, q0), hn::Mul(q1, q1)), hn::Mul(q2, q2)),
                           hn::Mul(hn::Set(d, 2.0f), off_diag));
    const VF bound = hn::Sqrt(hn::Sqrt(tr4));
    return hn::IfThenElseZero(hn::Gt(bound, hn::Zero(d)), hn::Div(hn::Set(d, omega), bound));
}

// Where the terms of a sweep go: float q of slot s's term at p[4 (s & mask) + q] (rows in
// turn) or p[4 ((s - lane) & mask) + lane + q kJacobiBlock] (wide blocks); mask = the ring's
// size - 1.
struct Terms {
    float* p;
    int mask;
};

// Where particle i's row lives in JacobiRows: entry k is slot `slot + k * step`, float q of
// its term at term(s) + q * comp.
struct RowAt {
    int slot, step, lane, comp, len, mask;
    int term(int s) const { return lane < 0 ? 4 * (s & mask) : 4 * ((s - lane) & mask) + lane; }
};
HWY_INLINE RowAt row_at(const JacobiRows& r, int i, int mask) {
    const int b = i / kJacobiBlock, lo = b * kJacobiBlock, st = r.start[b];
    const int32_t* off = r.csr->offsets.data();
    const int len = off[i + 1] - off[i];
    if (r.wide[b]) return {st + i - lo, kJacobiBlock, i - lo, kJacobiBlock, len, mask};
    return {st + off[i] - off[lo], 1, -1, 1, len, mask};
}

// A vector pass over particles [begin, end): `lanes(i, base, steps)` for each vector of
// particles i.. of a wide block (base: slot of entry 0 of lane 0; steps: the longest of their
// rows), `one(i)` for every other particle.
template <class Lanes, class One>
HWY_INLINE void for_rows(const JacobiRows& r, int begin, int end, Lanes lanes, One one) {
    int i = begin;
#if DRAPE_BLOCKS
    const DI di;
    const int n = static_cast<int>(hn::Lanes(di));
    const int32_t* off = r.csr->offsets.data();
    if (n <= kJacobiBlock) {
        for (; i < end && i % n != 0; ++i) one(i);
        for (; i + n <= end; i += n) {
            const int b = i / kJacobiBlock;
            if (!r.wide[b]) {
                for (int j = i; j < i + n; ++j) one(j);
                continue;
            }
            const VI len = hn::Sub(hn::LoadU(di, off + i + 1), hn::LoadU(di, off + i));
            lanes(i, r.start[b] + i % kJacobiBlock, hn::GetLane(hn::MaxOfLanes(di, len)));
        }
    }
#endif
    for (; i < end; ++i) one(i);
}

// The term of each entry of particle i's row seen from i, jacobi_term(x_i, x_other, w_i,
// w_other), stored at the entry's slot; rate[i] = jacobi_rate of their Gram sum in row order.
HWY_INLINE void terms_rates_one(const SubstepConsts& c, const JacobiRows& r, Terms out, const float* xw, float* rate,
                                int i) {
    const RowAt at = row_at(r, i, out.mask);
    const Vec3 xi = get3(xw, i);
    const float wi = xw[4 * i + 3];
    JacobiGram s;
    for (int k = 0; k < at.len; ++k) {
        const int slot = at.slot + k * at.step;
        const int32_t e = r.slots[slot];
        const int p = e >> 4;
        const float alpha = c.alpha[(e >> 1) & 3], rest = r.rest[slot];
        const Vec3 xp = get3(xw, p);
        const float wp = xw[4 * p + 3];
        const JacobiTerm t = jacobi_term(xi, xp, wi, wp, rest, alpha);
        float* q = out.p + at.term(slot);
        q[0] = t.n.x, q[at.comp] = t.n.y, q[2 * at.comp] = t.n.z, q[3 * at.comp] = t.dlambda;
        gram_add(s, t.n);
    }
    rate[i] = jacobi_rate(s, c.jacobi_scale);
}

// x_i += the sum of particle i's terms (seen from i: each added) scaled by jacobi_fraction of
// the two rates in a, b order: gather_jacobi's bits (cpu_kernels.h).
HWY_INLINE void apply_one(const JacobiRows& r, Terms in, const float* rate, const float* w, float* xw, int i) {
    const RowAt at = row_at(r, i, in.mask);
    Vec3 d{0.0f, 0.0f, 0.0f};
    for (int k = 0; k < at.len; ++k) {
        const int slot = at.slot + k * at.step;
        const int32_t e = r.slots[slot];
        const float* q = in.p + at.term(slot);
        JacobiTerm t;
        t.n = Vec3{q[0], q[at.comp], q[2 * at.comp]};
        t.dlambda = q[3 * at.comp];
        const bool b_side = (e & 1) != 0;
        const float rp = rate[e >> 4];
        jacobi_scale_term(t, b_side ? jacobi_fraction(rp, rate[i]) : jacobi_fraction(rate[i], rp));
        jacobi_add(d, t, w[i], false);  // the term points away from the other particle
    }
    Vec3 x = get3(xw, i);
    x += d;
    set3(xw, i, x);
}

#if DRAPE_BLOCKS
// The partners of one step's entries, one per lane (slot codes e[4 k]): their positions and
// inverse masses.
HWY_INLINE void load_partners(DF d, const float* xw, const int32_t* e, V3& p, VF& pw) {
    p.x = load_blocks<true>(d, xw, e);
    p.y = load_blocks<true>(d, xw, e + 1);
    p.z = load_blocks<true>(d, xw, e + 2);
    pw = load_blocks<true>(d, xw, e + 3);
    transpose4(d, p.x, p.y, p.z, pw);
}

// The terms of one step, one per lane.
struct TermLanes {
    V3 n;
    VF dlambda;
};

// jacobi_term per lane: o, ow the lanes' own particles, p, pw their partners.
HWY_INLINE TermLanes term_lanes(DF d, const V3& o, VF ow, const V3& p, VF pw, VF alpha, VF rest) {
    const V3 dd = sub(o, p);
    const VF l = length(dd);
    const VF wsum = hn::Add(hn::Add(ow, pw), alpha);
    const auto skip = hn::Or(hn::Lt(l, hn::Set(d, kMinConstraintLength)), hn::Eq(wsum, hn::Zero(d)));
    V3 n = mul(dd, hn::Div(hn::Set(d, 1.0f), l));
    VF dlambda = hn::Div(hn::Neg(hn::Sub(l, rest)), wsum);
    if (!hn::AllFalse(d, skip)) {  // rare: coincident particles, two pinned ends
        n = {hn::IfThenZeroElse(skip, n.x), hn::IfThenZeroElse(skip, n.y), hn::IfThenZeroElse(skip, n.z)};
        dlambda = hn::IfThenZeroElse(skip, dlambda);
    }
    return {n, dlambda};
}

// A step's terms at q, the lanes' place in it: n.x, n.y, n.z, dlambda, kJacobiBlock floats apart.
HWY_INLINE void store_term_lanes(DF d, const TermLanes& t, float* q) {
    hn::StoreU(t.n.x, d, q);
    hn::StoreU(t.n.y, d, q + kJacobiBlock);
    hn::StoreU(t.n.z, d, q + 2 * kJacobiBlock);
    hn::StoreU(t.dlambda, d, q + 3 * kJacobiBlock);
}

// gram_add per lane: the six sums of n n^T in JacobiGram's order.
HWY_INLINE void gram_add_lanes(VF* sum, const V3& n) {
    sum[0] = hn::Add(sum[0], hn::Mul(n.x, n.x));
    sum[1] = hn::Add(sum[1], hn::Mul(n.y, n.y));
    sum[2] = hn::Add(sum[2], hn::Mul(n.z, n.z));
    sum[3] = hn::Add(sum[3], hn::Mul(n.x, n.y));
    sum[4] = hn::Add(sum[4], hn::Mul(n.x, n.z));
    sum[5] = hn::Add(sum[5], hn::Mul(n.y, n.z));
}

// terms_rates_one for the vector of particles i.. of a wide block, one per lane: entry k of
// every lane in step k (base: the slot of lane 0's entry 0; steps: the longest row).
HWY_INLINE void terms_rates_lanes(const SubstepConsts& c, const JacobiRows& r, Terms out, const float* xw, float* rate,
                                  int i, int base, int steps) {
    const DF d;
    const DI di;
    V3 o;
    VF ow;
    hn::LoadInterleaved4(d, xw + 4 * i, o.x, o.y, o.z, ow);
    alignas(16) const float table[4] = {c.alpha[0], c.alpha[1], c.alpha[2], 0.0f};
    const VF alphas = hn::LoadDup128(d, table);
    const int j0 = i % kJacobiBlock;
    // Locals, so the stores below cannot make the compiler reload them.
    const int32_t* const codes = r.slots.data();
    const float* const rests = r.rest.data();
    float* const terms = out.p;
    const int mask = out.mask;
    const float* const x = xw;
    VF sum[6];
    for (VF& v : sum) v = hn::Zero(d);
    for (int k = 0; k < steps; ++k) {
        const int s = base + k * kJacobiBlock;
        const int32_t* e = codes + s;
        // Each entry's compliance: c.alpha of its type, bits 1-2 of its slot code.
        const VI type = hn::And(hn::ShiftRight<1>(hn::LoadU(di, e)), hn::Set(di, 3));
        const VF alpha = hn::TableLookupLanes(alphas, hn::IndicesFromVec(d, type));
        V3 p;
        VF pw;
        load_partners(d, x, e, p, pw);
        const TermLanes t = term_lanes(d, o, ow, p, pw, alpha, hn::LoadU(d, rests + s));
        store_term_lanes(d, t, terms + 4 * ((s - j0) & mask) + j0);
        gram_add_lanes(sum, t.n);
    }
    hn::StoreU(rate_lanes(d, sum, c.jacobi_scale), d, rate + i);
}
#endif

// terms_rates_one over particles [begin, end), a vector of them at a time where a wide block
// holds them (terms_rates_lanes: each term written at the slot's place in the step). Padding
// slots name the lane's own particle: a zero-length constraint, whose zero term leaves every
// sum unchanged (a sum that starts at +0 is never -0).
HWY_INLINE void terms_rates(const SubstepConsts& c, const JacobiRows& r, Terms out, const float* xw, float* rate,
                            int begin, int end) {
    for_rows(
        r, begin, end,
        [&](int i, int base, int steps) {
#if DRAPE_BLOCKS
            terms_rates_lanes(c, r, out, xw, rate, i, base, steps);
#else
            (void)c, (void)i, (void)base, (void)steps;
#endif
        },
        [&](int i) { terms_rates_one(c, r, out, xw, rate, i); });
}

// apply_one for a vector of particles: per lane d = 0, then d += n (w (f dlambda)) in row
// order, f = jacobi_fraction of the two rates in a, b order. Padding slots hold zero terms and
// add +0.
HWY_INLINE void apply(const JacobiRows& r, Terms in, const float* rate, const float* w, float* xw, int begin, int end) {
    for_rows(
        r, begin, end,
        [&](int i, int base, int steps) {
#if DRAPE_BLOCKS
            const DF d;
            const DI di;
            const VF ri = hn::LoadU(d, rate + i), wi = hn::LoadU(d, w + i);
            const int j0 = i % kJacobiBlock;
            V3 sum{hn::Zero(d), hn::Zero(d), hn::Zero(d)};
            for (int k = 0; k < steps; ++k) {
                const int s = base + k * kJacobiBlock;
                const VI e = hn::LoadU(di, r.slots.data() + s);
                const VF rp = hn::GatherIndex(d, rate, hn::ShiftRight<4>(e));
                const auto b_side = hn::RebindMask(d, hn::Ne(hn::And(e, hn::Set(di, 1)), hn::Zero(di)));
                const VF ra = hn::IfThenElse(b_side, rp, ri), rb = hn::IfThenElse(b_side, ri, rp);
                const VF f = hn::IfThenElse(hn::Lt(ra, rb), ra, rb);  // ra < rb ? ra : rb
                const float* q = in.p + 4 * ((s - j0) & in.mask) + j0;
                const V3 n{hn::LoadU(d, q), hn::LoadU(d, q + kJacobiBlock), hn::LoadU(d, q + 2 * kJacobiBlock)};
                const VF scale = hn::Mul(wi, hn::Mul(f, hn::LoadU(d, q + 3 * kJacobiBlock)));
                const V3 m = mul(n, scale);
                sum = add(sum, m);
            }
            VF x, y, z, wq;
            hn::LoadInterleaved4(d, xw + 4 * i, x, y, z, wq);
            hn::StoreInterleaved4(hn::Add(x, sum.x), hn::Add(y, sum.y), hn::Add(z, sum.z), wq, d, xw + 4 * i);
#else
            (void)i, (void)base, (void)steps;
#endif
        },
        [&](int i) { apply_one(r, in, rate, w, xw, i); });
}

// Particles of block b: [b kJacobiBlock, block_end).
HWY_INLINE int block_end(const JacobiRows& r, int b) {
    return std::min(static_cast<int>(r.csr->offsets.size()) - 1, (b + 1) * kJacobiBlock);
}
// Where the terms of block b of [first, last) go in a thread's scratch (JacobiRows::ring
// slots each: the sweep's ring, then the first `reach` blocks, then the last, whose partners
// may be another thread's and whose terms are made before the sweep), or with `strips`
// false, all in the ring.
HWY_INLINE Terms terms_of(const JacobiRows& r, float* scratch, int b, int first, int last, bool strips) {
    const int part = !strips ? 0 : b < first + r.reach ? 1 : b >= last - r.reach ? 2 : 0;
    return {scratch + part * 4 * static_cast<size_t>(r.ring), r.ring - 1};
}
HWY_INLINE bool in_strip(const JacobiRows& r, int b, int first, int last) {
    return b < first + r.reach || b >= last - r.reach;
}

void JacobiStrips(const SubstepConsts& c, const JacobiRows& r, float* scratch, const float* xw, float* rate,
                  int first, int last) {
    for (int b = first; b < last; ++b)
        if (in_strip(r, b, first, last))
            terms_rates(c, r, terms_of(r, scratch, b, first, last, true), xw, rate, b * kJacobiBlock,
                        block_end(r, b));
}

// Blocks [first, last) in one sweep: the terms and rates of block b, then the move of block
// b - reach, whose partners' rates are all known by then and whose positions no later
// block's terms read (their partners lie above b - reach). The terms go to a ring of the
// last reach + 1 blocks' slots, which stays in cache; with `strips`, those of the strips
// were made before (JacobiStrips).
void JacobiSweep(const SubstepConsts& c, const JacobiRows& r, float* scratch, float* rate, const float* w,
                 float* xw, int first, int last, bool strips) {
    for (int b = first; b < last + r.reach; ++b) {
        if (b < last && !(strips && in_strip(r, b, first, last)))
            terms_rates(c, r, terms_of(r, scratch, b, first, last, false), xw, rate, b * kJacobiBlock,
                        block_end(r, b));
        const int m = b - r.reach;
        if (m >= first)
            apply(r, terms_of(r, scratch, m, first, last, strips), rate, w, xw, m * kJacobiBlock, block_end(r, m));
    }
}

// The sparse pass (JacobiRows::sparse): each touched row alone, as the sweeps do a row one
// particle at a time, with its terms at their slots' places in all_terms (no ring: the
// moves follow every row's terms).
void JacobiSparseTerms(const SubstepConsts& c, JacobiRows& r, const float* xw, float* rate, int first, int last) {
    const Terms out{r.all_terms.data(), r.all_mask};
    for (int k = first; k < last; ++k) terms_rates_one(c, r, out, xw, rate, r.touched[k]);
}

// Particles [pfirst, plast): +0 added to each (what the sweeps add to a particle whose row is
// empty; it changes only a -0 coordinate), then the touched ones' moves. Adding +0 first
// leaves a move's bits alone: x + d with d the move's sum, which is never -0, is (x + 0) + d.
void JacobiSparseMoves(const JacobiRows& r, const float* rate, const float* w, float* xw, int pfirst, int plast) {
    for (int i = pfirst; i < plast; ++i)
        for (int q = 0; q < 3; ++q) xw[4 * i + q] += 0.0f;
    const Terms in{const_cast<float*>(r.all_terms.data()), r.all_mask};
    auto k = std::lower_bound(r.touched.begin(), r.touched.end(), pfirst);
    for (; k != r.touched.end() && *k < plast; ++k) apply_one(r, in, rate, w, xw, *k);
}

void JacobiPass(const SubstepConsts& c, JacobiRows& r, float* rate, const float* w, float* xw) {
    if (r.sparse()) {
        const int t = static_cast<int>(r.touched.size());
        JacobiSparseTerms(c, r, xw, rate, 0, t);
        JacobiSparseMoves(r, rate, w, xw, 0, static_cast<int>(r.csr->offsets.size()) - 1);
        return;
    }
    JacobiSweep(c, r, r.terms.data(), rate, w, xw, 0, static_cast<int>(r.start.size()), false);
}

}  // namespace HWY_NAMESPACE
}  // namespace drape::cpu
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace drape::cpu {

HWY_EXPORT(JacobiStrips);
HWY_EXPORT(JacobiSweep);
HWY_EXPORT(JacobiPass);
HWY_EXPORT(JacobiSparseTerms);
HWY_EXPORT(JacobiSparseMoves);

void jacobi_pass(const SubstepConsts& c, JacobiRows& rows, float* rate, const float* w, float* xw) {
    HWY_DYNAMIC_DISPATCH(JacobiPass)(c, rows, rate, w, xw);
}

void jacobi_sparse_terms(const SubstepConsts& c, JacobiRows& rows, const float* xw, float* rate, int first, int last) {
    HWY_DYNAMIC_DISPATCH(JacobiSparseTerms)(c, rows, xw, rate, first, last);
}

void jacobi_sparse_moves(const JacobiRows& rows, const float* rate, const float* w, float* xw, int pfirst, int plast) {
    HWY_DYNAMIC_DISPATCH(JacobiSparseMoves)(rows, rate, w, xw, pfirst, plast);
}

void jacobi_strips(const SubstepConsts& c, const JacobiRows& rows, float* scratch, const float* xw, float* rate,
                   int first, int last) {
    HWY_DYNAMIC_DISPATCH(JacobiStrips)(c, rows, scratch, xw, rate, first, last);
}

void jacobi_sweep(const SubstepConsts& c, const JacobiRows& rows, float* scratch, float* rate, const float* w,
                  float* xw, int first, int last) {
    HWY_DYNAMIC_DISPATCH(JacobiSweep)(c, rows, scratch, rate, w, xw, first, last, true);
}

}  // namespace drape::cpu
#endif  // HWY_ONCE
