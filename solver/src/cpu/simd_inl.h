// Vector basics shared by the CPU kernels (cpu_kernels.cpp, cpu_jacobi.cpp): Highway's
// per-target header pattern, included again for every target by foreach_target.h.
#if defined(DRAPE_CPU_SIMD_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef DRAPE_CPU_SIMD_INL_H_
#undef DRAPE_CPU_SIMD_INL_H_
#else
#define DRAPE_CPU_SIMD_INL_H_
#endif

#include <cstdint>

#include "hwy/highway.h"

#include "cpu/cpu_kernels.h"

HWY_BEFORE_NAMESPACE();
namespace drape::cpu {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
// Targets with whole 128-bit blocks take the vector path for passes; the 1-lane HWY_SCALAR
// target runs the formulas.
#define DRAPE_BLOCKS (HWY_TARGET != HWY_SCALAR)

struct V3 {
    VF x, y, z;
};

// a - b, a + b, a * s per component (math.h's operators).
HWY_INLINE V3 sub(const V3& a, const V3& b) { return {hn::Sub(a.x, b.x), hn::Sub(a.y, b.y), hn::Sub(a.z, b.z)}; }
HWY_INLINE V3 add(const V3& a, const V3& b) { return {hn::Add(a.x, b.x), hn::Add(a.y, b.y), hn::Add(a.z, b.z)}; }
HWY_INLINE V3 mul(const V3& a, VF s) { return {hn::Mul(a.x, s), hn::Mul(a.y, s), hn::Mul(a.z, s)}; }
HWY_INLINE V3 select(hn::Mask<DF> m, const V3& yes, const V3& no) {
    return {hn::IfThenElse(m, yes.x, no.x), hn::IfThenElse(m, yes.y, no.y), hn::IfThenElse(m, yes.z, no.z)};
}
// length(): sqrtf(dot(d, d)), dot = (x*x + y*y) + z*z.
HWY_INLINE VF length(const V3& d) {
    return hn::Sqrt(hn::Add(hn::Add(hn::Mul(d.x, d.x), hn::Mul(d.y, d.y)), hn::Mul(d.z, d.z)));
}
HWY_INLINE void store3(DF d, const V3& v, Vec3* p) { hn::StoreInterleaved3(v.x, v.y, v.z, d, &p->x); }
HWY_INLINE V3 splat3(DF d, Vec3 v) { return {hn::Set(d, v.x), hn::Set(d, v.y), hn::Set(d, v.z)}; }

#if DRAPE_BLOCKS
// Block k of the result holds the 4 floats of particle idx[4 k], or with kCode of the
// particle of JacobiRows slot code idx[4 k] (its byte offset in a 16-byte-per-particle array
// with the low 4 bits cleared).
template <bool kCode = false, class D>
HWY_INLINE hn::Vec<D> load_blocks(D d, const float* xw, const int32_t* idx) {
    if constexpr (hn::MaxLanes(d) <= 4) {
        if constexpr (kCode) return hn::LoadU(d, reinterpret_cast<const float*>(reinterpret_cast<const char*>(xw) + (idx[0] & ~15)));
        return hn::LoadU(d, xw + 4 * idx[0]);
    } else {
        const hn::Half<D> dh;
        constexpr size_t kHalfBlocks = hn::MaxLanes(dh) / 4;
        return hn::Combine(d, load_blocks<kCode>(dh, xw, idx + 4 * kHalfBlocks), load_blocks<kCode>(dh, xw, idx));
    }
}
template <class D>
HWY_INLINE void store_blocks(D d, hn::Vec<D> v, float* xw, const int32_t* idx) {
    if constexpr (hn::MaxLanes(d) <= 4) {
        hn::StoreU(v, d, xw + 4 * idx[0]);
    } else {
        const hn::Half<D> dh;
        constexpr size_t kHalfBlocks = hn::MaxLanes(dh) / 4;
        store_blocks(dh, hn::LowerHalf(dh, v), xw, idx);
        store_blocks(dh, hn::UpperHalf(dh, v), xw, idx + 4 * kHalfBlocks);
    }
}
// 4x4 transpose inside every 128-bit block (its own inverse).
HWY_INLINE void transpose4(DF d, VF& a, VF& b, VF& c, VF& e) {
    const hn::RepartitionToWide<hn::RebindToUnsigned<DF>> d64;
    const VF t0 = hn::InterleaveLower(d, a, b), t1 = hn::InterleaveUpper(d, a, b);
    const VF t2 = hn::InterleaveLower(d, c, e), t3 = hn::InterleaveUpper(d, c, e);
    a = hn::BitCast(d, hn::InterleaveLower(d64, hn::BitCast(d64, t0), hn::BitCast(d64, t2)));
    b = hn::BitCast(d, hn::InterleaveUpper(d64, hn::BitCast(d64, t0), hn::BitCast(d64, t2)));
    c = hn::BitCast(d, hn::InterleaveLower(d64, hn::BitCast(d64, t1), hn::BitCast(d64, t3)));
    e = hn::BitCast(d, hn::InterleaveUpper(d64, hn::BitCast(d64, t1), hn::BitCast(d64, t3)));
}
// Lane i of the results is particle idx[i] (positions and inverse mass).
HWY_INLINE void load_particles(DF d, const float* xw, const int32_t* idx, V3& x, VF& w) {
    x.x = load_blocks(d, xw, idx);
    x.y = load_blocks(d, xw, idx + 1);
    x.z = load_blocks(d, xw, idx + 2);
    w = load_blocks(d, xw, idx + 3);
    transpose4(d, x.x, x.y, x.z, w);
}
HWY_INLINE void store_particles(DF d, V3 x, VF w, float* xw, const int32_t* idx) {
    transpose4(d, x.x, x.y, x.z, w);
    store_blocks(d, x.x, xw, idx);
    store_blocks(d, x.y, xw, idx + 1);
    store_blocks(d, x.z, xw, idx + 2);
    store_blocks(d, w, xw, idx + 3);
}
#endif  // DRAPE_BLOCKS

}  // namespace HWY_NAMESPACE
}  // namespace drape::cpu
HWY_AFTER_NAMESPACE();
#endif  // DRAPE_CPU_SIMD_INL_H_
