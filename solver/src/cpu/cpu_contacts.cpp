// Highway compiles this file once per SIMD target (foreach_target.h re-includes it), as
// cpu_kernels.cpp. Every vector expression mirrors a line of common/self_collision_math.h
// with the same operands in the same order.
//
// The solve puts one particle in each lane: its list's slot k for all lanes is one load
// (cpu_contacts.h kSelfListBlock), its partners' positions are gathered. Most listed pairs
// are not touching in a given substep (a list holds every pair within the query distance),
// so a slot where no lane touches costs the gathers and the distance test only.

#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu/cpu_contacts.cpp"
#include <cstring>

#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "cpu/cpu_contacts.h"
#include "cpu/cpu_kernels.h"
#include "cpu/simd_inl.h"

HWY_BEFORE_NAMESPACE();
namespace drape::cpu {
namespace HWY_NAMESPACE {

// One particle with the formula (range ends, 1-lane targets); notes it in `moved` if its
// position's bits changed.
HWY_INLINE void solve_one(const SelfConsts& s, const SelfSolveArrays& a, float* out, int32_t* moved, int& count,
                          int i) {
    const Vec3 p =
        self_contact_position(i, s, a.xw, a.p4, 4, a.w, 1, a.list + list_slot(i, 0), kSelfListBlock, a.count[i]);
    set3(out, i, p);
    const Vec3 x = get3(a.xw, i);
    if (std::memcmp(&p, &x, sizeof p) != 0) moved[count++] = i;
}

#if DRAPE_BLOCKS
// xyz of the particles at 4-float indices j4 (4 j).
HWY_INLINE V3 gather3(DF d, const float* base, hn::Vec<DI> j4) {
    return {hn::GatherIndex(d, base, j4), hn::GatherIndex(d, base + 1, j4), hn::GatherIndex(d, base + 2, j4)};
}

// The lanes of mask bits `m` (lane 0 lowest) from particle i on, into moved.
HWY_INLINE void note_lanes(uint64_t m, int i, int32_t* moved, int& count) {
    for (; m != 0; m &= m - 1) moved[count++] = i + static_cast<int>(__builtin_ctzll(m));
}

HWY_INLINE uint64_t mask_bits(DI di, hn::Mask<DI> m) {
    uint8_t bits[8] = {};
    hn::StoreMaskBits(di, m, bits);
    uint64_t v = 0;
    for (size_t b = 0; b < (hn::Lanes(di) + 7) / 8; ++b) v |= static_cast<uint64_t>(bits[b]) << (8 * b);
    return v;
}

// Bits differ in any component.
HWY_INLINE hn::Mask<DI> changed(DI di, const V3& a, const V3& b) {
    const auto same = [&](VF u, VF v) { return hn::Eq(hn::BitCast(di, u), hn::BitCast(di, v)); };
    return hn::Not(hn::And(hn::And(same(a.x, b.x), same(a.y, b.y)), same(a.z, b.z)));
}

// self_contact_position for the particles i .. i + lanes - 1 (i a multiple of the lanes).
HWY_INLINE void solve_lanes(DF d, const SelfConsts& s, const SelfSolveArrays& a, float* out, int32_t* moved,
                            int& moved_count, int i) {
    const DI di;
    V3 xi, pi;
    VF xw3, pw3;
    hn::LoadInterleaved4(d, a.xw + 4 * i, xi.x, xi.y, xi.z, xw3);
    hn::LoadInterleaved4(d, a.p4 + 4 * i, pi.x, pi.y, pi.z, pw3);
    const VF wi = hn::LoadU(d, a.w + i);
    const VI count = hn::Min(hn::LoadU(di, a.count + i), hn::Set(di, kSelfMaxNeighbours));
    const int slots = hn::GetLane(hn::MaxOfLanes(di, count));
    const V3 di_move = sub(xi, pi);
    const VF contact = hn::Set(d, s.contact), contact2 = hn::Set(d, s.contact2);
    const VF min2 = hn::Set(d, kMinConstraintLength * kMinConstraintLength);
    const VF friction = hn::Set(d, s.friction), one = hn::Set(d, 1.0f), lift = hn::Set(d, s.lift);
    const VI self = hn::Iota(di, i);  // what lanes past their list's end read: in bounds
    const int32_t* slot = a.list + list_slot(i, 0);
    V3 sum{hn::Zero(d), hn::Zero(d), hn::Zero(d)};
    VF hits = hn::Zero(d);
    for (int k = 0; k < slots; ++k, slot += kSelfListBlock) {
        const auto listed = hn::Gt(count, hn::Set(di, k));
        const VI j = hn::IfThenElse(listed, hn::LoadU(di, slot), self);
        const VI j4 = hn::ShiftLeft<2>(j);
        const V3 xj = gather3(d, a.xw, j4);
        const V3 dd = sub(xi, xj);
        const VF d2 = hn::Add(hn::Add(hn::Mul(dd.x, dd.x), hn::Mul(dd.y, dd.y)), hn::Mul(dd.z, dd.z));
        const auto hit = hn::And(hn::RebindMask(d, listed), hn::And(hn::Lt(d2, contact2), hn::Gt(d2, min2)));
        if (hn::AllFalse(d, hit)) continue;
        const VF share = hn::Div(wi, hn::Add(wi, hn::GatherIndex(d, a.w, j)));
        const VF len = hn::Sqrt(d2);
        const V3 pj = gather3(d, a.p4, j4);
        const V3 ds = sub(pi, pj);  // self_gap of the pair's distance at the substep's start
        const VF start = hn::Sqrt(hn::Add(hn::Add(hn::Mul(ds.x, ds.x), hn::Mul(ds.y, ds.y)), hn::Mul(ds.z, ds.z)));
        const VF t = hn::Add(start, lift), g = hn::Sub(t, len);
        const VF held = hn::IfThenElse(hn::Gt(g, lift), lift, hn::IfThenElseZero(hn::Gt(g, hn::Zero(d)), g));
        const VF gap = hn::IfThenElse(hn::Lt(t, contact), held, hn::Sub(contact, len));
        const V3 push = mul(dd, hn::Mul(hn::Div(gap, len), share));
        const V3 slip = mul(sub(sub(xj, pj), di_move), hn::Mul(friction, share));
        sum = select(hit, add(sum, add(push, slip)), sum);
        hits = hn::Add(hits, hn::IfThenElseZero(hit, one));
    }
    const auto touched = hn::And(hn::Not(hn::Eq(wi, hn::Zero(d))), hn::Gt(hits, hn::Zero(d)));
    const V3 r = select(touched, add(xi, mul(sum, hn::Div(one, hits))), xi);
    hn::StoreInterleaved4(r.x, r.y, r.z, xw3, d, out + 4 * i);
    note_lanes(mask_bits(di, changed(di, r, xi)), i, moved, moved_count);
}
#endif

int SelfSolve(const SelfConsts& s, const SelfSolveArrays& a, float* out, int32_t* moved, int begin, int end) {
    int i = begin, count = 0;
#if DRAPE_BLOCKS
    const DF d;
    const int n = static_cast<int>(hn::Lanes(d));
    for (; i < end && i % n != 0; ++i) solve_one(s, a, out, moved, count, i);
    for (; i + n <= end; i += n) solve_lanes(d, s, a, out, moved, count, i);
#endif
    for (; i < end; ++i) solve_one(s, a, out, moved, count, i);
    return count;
}

int NearCandidates(Vec3 xi, int i, const float* c4, int count, float query2, int32_t* out) {
    int k = 0, found = 0;
#if DRAPE_BLOCKS
    const DF d;
    const DI di;
    const int n = static_cast<int>(hn::Lanes(d));
    const VF px = hn::Set(d, xi.x), py = hn::Set(d, xi.y), pz = hn::Set(d, xi.z), q2 = hn::Set(d, query2);
    const VI self = hn::Set(di, i);
    for (; k < count; k += n) {  // the candidates are padded to whole vectors
        VF x, y, z, j;
        hn::LoadInterleaved4(d, c4 + 4 * k, x, y, z, j);
        const VF dx = hn::Sub(px, x), dy = hn::Sub(py, y), dz = hn::Sub(pz, z);
        const VF d2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
        const auto near = hn::And(hn::RebindMask(di, hn::Lt(d2, q2)), hn::Not(hn::Eq(hn::BitCast(di, j), self)));
        // The lanes in order (Highway's CompressStore rebuilds its lookup table on every call).
        note_lanes(mask_bits(di, near), k, out, found);
    }
#endif
    for (; k < count; ++k) {
        const Vec3 dd = xi - get3(c4, k);
        if (candidate_particle(c4, k) != i && dot(dd, dd) < query2) out[found++] = k;
    }
    return found;
}

void DisplacementBoxOf(const float* xw, const float* built, int begin, int end, DisplacementBox& box) {
    int i = begin;
#if DRAPE_BLOCKS
    // Whole 4-float particles per vector: lane l holds component l % 4 (the 4th: ignored).
    const DF d;
    const DI di;
    const int n = static_cast<int>(hn::Lanes(d));
    VI lo = hn::Set(di, hwy::LimitsMax<int32_t>()), hi = hn::Set(di, hwy::LimitsMin<int32_t>());
    const VI magnitude = hn::Set(di, 0x7fffffff);
    for (; i + n / 4 <= end; i += n / 4) {
        const VI f = hn::BitCast(di, hn::Sub(hn::LoadU(d, xw + 4 * i), hn::LoadU(d, built + 4 * i)));
        const VI key = hn::Xor(f, hn::And(hn::ShiftRight<31>(f), magnitude));  // ordered_key
        lo = hn::Min(lo, key);
        hi = hn::Max(hi, key);
    }
    HWY_ALIGN int32_t l[HWY_MAX_BYTES / 4], h[HWY_MAX_BYTES / 4];
    hn::Store(lo, di, l);
    hn::Store(hi, di, h);
    for (int lane = 0; lane < n; ++lane) {
        const int c = lane % 4;
        if (c == 3) continue;
        box.k[c] = l[lane] < box.k[c] ? l[lane] : box.k[c];
        box.k[3 + c] = h[lane] > box.k[3 + c] ? h[lane] : box.k[3 + c];
    }
#endif
    for (; i < end; ++i) grow_box(box, get3(xw, i), get3(built, i));
}

}  // namespace HWY_NAMESPACE
}  // namespace drape::cpu
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace drape::cpu {

HWY_EXPORT(SelfSolve);
HWY_EXPORT(DisplacementBoxOf);
HWY_EXPORT(NearCandidates);

int near_candidates(Vec3 xi, int i, const float* c4, int count, float query2, int32_t* out) {
    return HWY_DYNAMIC_DISPATCH(NearCandidates)(xi, i, c4, count, query2, out);
}

int self_solve(const SelfConsts& s, const SelfSolveArrays& a, float* out, int32_t* moved, int begin, int end) {
    return HWY_DYNAMIC_DISPATCH(SelfSolve)(s, a, out, moved, begin, end);
}

void displacement_box(const float* xw, const float* built, int begin, int end, DisplacementBox& box) {
    HWY_DYNAMIC_DISPATCH(DisplacementBoxOf)(xw, built, begin, end, box);
}

}  // namespace drape::cpu
#endif  // HWY_ONCE
