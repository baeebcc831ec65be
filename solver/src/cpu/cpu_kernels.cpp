// Highway compiles this file once per SIMD target (foreach_target.h re-includes it) and
// HWY_DYNAMIC_DISPATCH calls the best one the CPU supports. Every vector expression below
// mirrors a line of common/constraint_math.h with the same operands in the same order:
// a + b, a * b and a / b are IEEE and commutative, so only the grouping has to match.
//
// A pass reaches its particles through indices. Per-float gathers and scatters (8 gathers and
// 6 scatters per vector of constraints) measured 1.7x slower here than one 16-byte load or
// store per particle plus a 4x4 transpose per 128-bit block (docs/BENCHMARKS.md, "CPU
// kernels"), hence the x y z w layout.

// Scalable-vector targets (SVE, RVV) have no fixed number of 128-bit blocks; arm64 runs NEON.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu/cpu_kernels.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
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
// Block k of the result holds the x y z w of particle idx[4 k].
template <class D>
HWY_INLINE hn::Vec<D> load_blocks(D d, const float* xw, const int32_t* idx) {
    if constexpr (hn::MaxLanes(d) <= 4) {
        return hn::LoadU(d, xw + 4 * idx[0]);
    } else {
        const hn::Half<D> dh;
        constexpr size_t kHalfBlocks = hn::MaxLanes(dh) / 4;
        return hn::Combine(d, load_blocks(dh, xw, idx + 4 * kHalfBlocks), load_blocks(dh, xw, idx));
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

// x * (1 - f) + prev * f: the friction blend of integrate_particle.
HWY_INLINE V3 blend(const V3& x, VF one_minus_f, const V3& prev, VF f) {
    return add(mul(x, one_minus_f), mul(prev, f));
}

// integrate_particle for a vector of particles; x0 is the start position (prev).
HWY_INLINE void integrate_lanes(DF d, const SubstepConsts& c, VF w, V3& x, V3& v) {
    const V3 x0 = x;
    const V3 nv = add(v, splat3(d, c.gravity_dt));
    V3 nx = add(x0, mul(nv, hn::Set(d, c.dt)));
    const VF f = hn::Set(d, c.friction);
    const VF omf = hn::Set(d, 1.0f - c.friction);
    if (c.sphere) {
        const V3 center = splat3(d, c.sphere_center);
        const VF reach = hn::Set(d, c.sphere_reach);
        const auto hit = hn::Lt(length(sub(nx, center)), reach);
        const V3 b = blend(nx, omf, x0, f);
        const V3 db = sub(b, center);
        const VF len = length(db);
        const auto out = hn::Gt(len, hn::Set(d, kMinConstraintLength));
        const V3 projected = add(center, mul(db, hn::Div(reach, len)));
        nx = select(hit, select(out, projected, b), nx);
    }
    if (c.ground) {
        const VF gy = hn::Set(d, c.ground_y);
        const auto low = hn::Lt(nx.y, gy);
        V3 b = blend(nx, omf, x0, f);
        b.y = gy;
        nx = select(low, b, nx);
    }
    const auto moves = hn::Not(hn::Eq(w, hn::Zero(d)));  // w == 0: pinned, stays put
    x = select(moves, nx, x0);
    v = select(moves, nv, v);
}

// One particle with the formulas (ends of ranges, 1-lane targets).
HWY_INLINE void integrate_one(const SubstepConsts& c, const ParticleArrays& p, int i, bool fold_velocity) {
    Vec3 x = get3(p.xw, i), v = get3(p.v4, i), prev = get3(p.p4, i);
    if (fold_velocity) v = substep_velocity(c, x, prev);
    integrate_particle(c, p.w[i], x, v, prev);
    set3(p.xw, i, x);
    set3(p.v4, i, v);
    set3(p.p4, i, prev);
}

void Integrate(const SubstepConsts& c, const ParticleArrays& p, int begin, int end, bool fold_velocity) {
    int i = begin;
#if DRAPE_BLOCKS
    // n particles = 4 vectors of each array. The transposes put particle i + j n/4 + k in lane
    // 4 k + j of every component vector: a permutation, undone by the same transposes.
    const DF d;
    const int n = static_cast<int>(hn::Lanes(d));
    const VF inv_dt = hn::Set(d, c.inv_dt);
    for (; i + n <= end; i += n) {
        float* xw = p.xw + 4 * i;
        float* v4 = p.v4 + 4 * i;
        float* p4 = p.p4 + 4 * i;
        VF r[4], u[4];
        for (int j = 0; j < 4; ++j) {
            r[j] = hn::LoadU(d, xw + j * n);
            // substep_velocity per float (the 4th is scratch): (x - prev) * inv_dt.
            u[j] = fold_velocity ? hn::Mul(hn::Sub(r[j], hn::LoadU(d, p4 + j * n)), inv_dt) : hn::LoadU(d, v4 + j * n);
            hn::StoreU(r[j], d, p4 + j * n);  // prev = x
        }
        transpose4(d, r[0], r[1], r[2], r[3]);
        transpose4(d, u[0], u[1], u[2], u[3]);
        V3 x{r[0], r[1], r[2]}, v{u[0], u[1], u[2]};
        integrate_lanes(d, c, r[3], x, v);
        r[0] = x.x, r[1] = x.y, r[2] = x.z;
        u[0] = v.x, u[1] = v.y, u[2] = v.z;
        transpose4(d, r[0], r[1], r[2], r[3]);
        transpose4(d, u[0], u[1], u[2], u[3]);
        for (int j = 0; j < 4; ++j) {
            hn::StoreU(r[j], d, xw + j * n);
            hn::StoreU(u[j], d, v4 + j * n);
        }
    }
#endif
    for (; i < end; ++i) integrate_one(c, p, i, fold_velocity);
}

void Velocity(const SubstepConsts& c, const ParticleArrays& p, int begin, int end) {
    // Per float, (x - prev) * inv_dt: no lane crosses a particle.
    const hn::ScalableTag<float> d;
    const int n = static_cast<int>(hn::Lanes(d));
    const auto inv_dt = hn::Set(d, c.inv_dt);
    int f = 4 * begin;
    for (; f + n <= 4 * end; f += n)
        hn::StoreU(hn::Mul(hn::Sub(hn::LoadU(d, p.xw + f), hn::LoadU(d, p.p4 + f)), inv_dt), d, p.v4 + f);
    for (int i = f / 4; i < end; ++i) set3(p.v4, i, substep_velocity(c, get3(p.xw, i), get3(p.p4, i)));
}

// distance_correction for a vector of constraints: g = d * (dlambda / len), 0 where skipped.
HWY_INLINE V3 correction_lanes(DF d, const V3& xa, const V3& xb, VF wa, VF wb, VF rest, VF alpha) {
    const V3 dd = sub(xa, xb);
    const VF len = length(dd);
    const VF wsum = hn::Add(hn::Add(wa, wb), alpha);
    const auto skip = hn::Or(hn::Lt(len, hn::Set(d, kMinConstraintLength)), hn::Eq(wsum, hn::Zero(d)));
    const VF dlambda = hn::Div(hn::Neg(hn::Sub(len, rest)), wsum);
    const V3 g = mul(dd, hn::Div(dlambda, len));
    return {hn::IfThenZeroElse(skip, g.x), hn::IfThenZeroElse(skip, g.y), hn::IfThenZeroElse(skip, g.z)};
}

// One constraint with the formula itself (ends of ranges, 1-lane targets).
HWY_INLINE Vec3 correction_one(const ConstraintArrays& k, const float* xw, int c) {
    const int32_t a = k.a[c], b = k.b[c];
    return distance_correction(get3(xw, a), get3(xw, b), xw[4 * a + 3], xw[4 * b + 3], k.rest[c],
                               k.alpha[c]);
}

void SolveColored(const ConstraintArrays& k, float* xw, int begin, int end) {
    int c = begin;
    // The lanes of one vector belong to one color, so their particles are distinct: loading
    // all of them before storing any gives what the serial loop gives one by one.
#if DRAPE_BLOCKS
    const DF d;
    const int n = static_cast<int>(hn::Lanes(d));
    for (; c + n <= end; c += n) {
        V3 xa, xb;
        VF wa, wb;
        load_particles(d, xw, k.a + c, xa, wa);
        load_particles(d, xw, k.b + c, xb, wb);
        const V3 g = correction_lanes(d, xa, xb, wa, wb, hn::LoadU(d, k.rest + c), hn::LoadU(d, k.alpha + c));
        store_particles(d, add(xa, mul(g, wa)), wa, xw, k.a + c);
        store_particles(d, sub(xb, mul(g, wb)), wb, xw, k.b + c);
    }
#endif
    for (; c < end; ++c) {
        const int32_t a = k.a[c], b = k.b[c];
        const Vec3 g = correction_one(k, xw, c);
        const float wa = xw[4 * a + 3], wb = xw[4 * b + 3];
        Vec3 xa = get3(xw, a), xb = get3(xw, b);
        xa += wa * g;
        xb -= wb * g;
        set3(xw, a, xa);
        set3(xw, b, xb);
    }
}

void JacobiCorrections(const ConstraintArrays& k, const float* xw, Vec3* g, int begin, int end) {
    int c = begin;
#if DRAPE_BLOCKS
    const DF d;
    const int n = static_cast<int>(hn::Lanes(d));
    for (; c + n <= end; c += n) {
        V3 xa, xb;
        VF wa, wb;
        load_particles(d, xw, k.a + c, xa, wa);
        load_particles(d, xw, k.b + c, xb, wb);
        store3(d, correction_lanes(d, xa, xb, wa, wb, hn::LoadU(d, k.rest + c), hn::LoadU(d, k.alpha + c)), g + c);
    }
#endif
    for (; c < end; ++c) g[c] = correction_one(k, xw, c);
}

int Lanes() { return static_cast<int>(hn::Lanes(DF())); }

}  // namespace HWY_NAMESPACE
}  // namespace drape::cpu
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace drape::cpu {

HWY_EXPORT(Integrate);
HWY_EXPORT(Velocity);
HWY_EXPORT(SolveColored);
HWY_EXPORT(JacobiCorrections);
HWY_EXPORT(Lanes);

void integrate(const SubstepConsts& c, const ParticleArrays& p, int begin, int end, bool fold_velocity) {
    HWY_DYNAMIC_DISPATCH(Integrate)(c, p, begin, end, fold_velocity);
}

void velocity(const SubstepConsts& c, const ParticleArrays& p, int begin, int end) {
    HWY_DYNAMIC_DISPATCH(Velocity)(c, p, begin, end);
}

void solve_colored(const ConstraintArrays& k, float* xw, int begin, int end) {
    HWY_DYNAMIC_DISPATCH(SolveColored)(k, xw, begin, end);
}

void jacobi_corrections(const ConstraintArrays& k, const float* xw, Vec3* g, int begin, int end) {
    HWY_DYNAMIC_DISPATCH(JacobiCorrections)(k, xw, g, begin, end);
}

void jacobi_apply(const SubstepConsts& c, const Csr& adjacency, const Vec3* g, const float* w, float* xw,
                  int begin, int end) {
    const int32_t* off = adjacency.offsets.data();
    const int32_t* ent = adjacency.entries.data();
    for (int i = begin; i < end; ++i) {
        Vec3 x = get3(xw, i);
        x += jacobi_particle_scale(c.jacobi_scale, off[i + 1] - off[i]) * gather_jacobi(ent, off[i], off[i + 1], g, w[i]);
        set3(xw, i, x);
    }
}

int simd_lanes() { return HWY_DYNAMIC_DISPATCH(Lanes)(); }

std::string simd_target() {
    // Dispatch picks the best supported target: the lowest bit, the first in this list.
    const std::vector<int64_t> here = hwy::SupportedAndGeneratedTargets();
    return hwy::TargetName(here.empty() ? HWY_STATIC_TARGET : here.front());
}

std::vector<int64_t> simd_targets_here() { return hwy::SupportedAndGeneratedTargets(); }

void force_simd_target(int64_t target) { hwy::SetSupportedTargetsForTest(target); }

}  // namespace drape::cpu
#endif  // HWY_ONCE
