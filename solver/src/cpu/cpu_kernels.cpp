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

// The surfaces of finish_substep for a vector of particles (before v = (x - prev) / dt).
HWY_INLINE void surfaces_lanes(DF d, const SubstepConsts& c, VF w, V3& x) {
    const auto moves = hn::Not(hn::Eq(w, hn::Zero(d)));
    if (c.sphere) {
        const V3 center = splat3(d, c.sphere_center);
        const V3 dd = sub(x, center);
        const VF d2 = hn::Add(hn::Add(hn::Mul(dd.x, dd.x), hn::Mul(dd.y, dd.y)), hn::Mul(dd.z, dd.z));
        // Almost always every lane is well outside: skip the square root and the division.
        // (The margin keeps every lane the exact test below could take.)
        const float r_margin = 1.001f * c.sphere_radius;
        if (!hn::AllFalse(d, hn::And(moves, hn::Lt(d2, hn::Set(d, r_margin * r_margin))))) {
            const VF radius = hn::Set(d, c.sphere_radius);
            const VF len = hn::Sqrt(d2);  // length(dd)
            const auto inside = hn::And(hn::Lt(len, radius), hn::Gt(len, hn::Set(d, kMinConstraintLength)));
            x = select(hn::And(moves, inside), add(center, mul(dd, hn::Div(radius, len))), x);
        }
    }
    if (c.ground) {
        const auto low = hn::And(moves, hn::Lt(x.y, hn::Zero(d)));
        x.y = hn::IfThenElse(low, hn::Zero(d), x.y);
    }
}

// substep_velocity per component: (x - prev) * inv_dt.
HWY_INLINE V3 velocity_lanes(const V3& x, const V3& prev, VF inv_dt) { return mul(sub(x, prev), inv_dt); }

// One particle with the formulas (ends of ranges, 1-lane targets).
HWY_INLINE void integrate_one(const SubstepConsts& c, const ParticleArrays& p, int i, bool fold_velocity) {
    Vec3 x = get3(p.xw, i), v = get3(p.v4, i), prev = get3(p.p4, i);
    if (fold_velocity) v = finish_substep(c, p.w[i], x, prev);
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
            u[j] = hn::LoadU(d, (fold_velocity ? p4 : v4) + j * n);
        }
        transpose4(d, r[0], r[1], r[2], r[3]);
        transpose4(d, u[0], u[1], u[2], u[3]);
        V3 x{r[0], r[1], r[2]}, v{u[0], u[1], u[2]};
        if (fold_velocity) {  // finish_substep of the previous substep: u holds prev
            surfaces_lanes(d, c, r[3], x);
            v = velocity_lanes(x, v, inv_dt);
        }
        VF q[4] = {x.x, x.y, x.z, r[3]};  // prev = x
        integrate_lanes(d, c, r[3], x, v);
        r[0] = x.x, r[1] = x.y, r[2] = x.z;
        u[0] = v.x, u[1] = v.y, u[2] = v.z;
        transpose4(d, r[0], r[1], r[2], r[3]);
        transpose4(d, u[0], u[1], u[2], u[3]);
        transpose4(d, q[0], q[1], q[2], q[3]);
        for (int j = 0; j < 4; ++j) {
            hn::StoreU(r[j], d, xw + j * n);
            hn::StoreU(u[j], d, v4 + j * n);
            hn::StoreU(q[j], d, p4 + j * n);
        }
    }
#endif
    for (; i < end; ++i) integrate_one(c, p, i, fold_velocity);
}

void Velocity(const SubstepConsts& c, const ParticleArrays& p, int begin, int end) {
    int i = begin;
#if DRAPE_BLOCKS
    const DF d;
    const int n = static_cast<int>(hn::Lanes(d));
    const VF inv_dt = hn::Set(d, c.inv_dt);
    for (; i + n <= end; i += n) {
        float* xw = p.xw + 4 * i;
        float* v4 = p.v4 + 4 * i;
        const float* p4 = p.p4 + 4 * i;
        VF r[4], u[4];
        for (int j = 0; j < 4; ++j) {
            r[j] = hn::LoadU(d, xw + j * n);
            u[j] = hn::LoadU(d, p4 + j * n);
        }
        transpose4(d, r[0], r[1], r[2], r[3]);
        transpose4(d, u[0], u[1], u[2], u[3]);
        V3 x{r[0], r[1], r[2]};
        surfaces_lanes(d, c, r[3], x);
        const V3 v = velocity_lanes(x, V3{u[0], u[1], u[2]}, inv_dt);
        r[0] = x.x, r[1] = x.y, r[2] = x.z;
        u[0] = v.x, u[1] = v.y, u[2] = v.z;  // u[3]: scratch
        transpose4(d, r[0], r[1], r[2], r[3]);
        transpose4(d, u[0], u[1], u[2], u[3]);
        for (int j = 0; j < 4; ++j) {
            hn::StoreU(r[j], d, xw + j * n);
            hn::StoreU(u[j], d, v4 + j * n);
        }
    }
#endif
    for (; i < end; ++i) {
        Vec3 x = get3(p.xw, i);
        set3(p.v4, i, finish_substep(c, p.w[i], x, get3(p.p4, i)));
        set3(p.xw, i, x);
    }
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

// jacobi_term for a vector of constraints: n = d * (1 / len), dlambda = -(len - rest) / wsum,
// both 0 where skipped; stored as the 16-byte JacobiTerm (n.x n.y n.z dlambda).
void JacobiTerms(const ConstraintArrays& k, const float* xw, JacobiTerm* g, int begin, int end) {
    int c = begin;
#if DRAPE_BLOCKS
    const DF d;
    const int n = static_cast<int>(hn::Lanes(d));
    for (; c + n <= end; c += n) {
        V3 xa, xb;
        VF wa, wb;
        load_particles(d, xw, k.a + c, xa, wa);
        load_particles(d, xw, k.b + c, xb, wb);
        const V3 dd = sub(xa, xb);
        const VF len = length(dd);
        const VF wsum = hn::Add(hn::Add(wa, wb), hn::LoadU(d, k.alpha + c));
        const auto skip = hn::Or(hn::Lt(len, hn::Set(d, kMinConstraintLength)), hn::Eq(wsum, hn::Zero(d)));
        const V3 nn = mul(dd, hn::Div(hn::Set(d, 1.0f), len));
        const VF dlambda = hn::Div(hn::Neg(hn::Sub(len, hn::LoadU(d, k.rest + c))), wsum);
        hn::StoreInterleaved4(hn::IfThenZeroElse(skip, nn.x), hn::IfThenZeroElse(skip, nn.y),
                              hn::IfThenZeroElse(skip, nn.z), hn::IfThenZeroElse(skip, dlambda), d,
                              reinterpret_cast<float*>(g + c));
    }
#endif
    for (; c < end; ++c) {
        const int32_t a = k.a[c], b = k.b[c];
        g[c] = jacobi_term(get3(xw, a), get3(xw, b), xw[4 * a + 3], xw[4 * b + 3], k.rest[c], k.alpha[c]);
    }
}

// gather_jacobi_rate for a vector of particles, one per lane: row entry k of every lane in
// step k (lanes whose row has ended keep their sums), the six Gram sums and the bound in the
// scalar formula's order. Rows are short and random: gathers instead of a scalar loop per
// particle, whose six dependent sums were the cost (docs/BENCHMARKS.md, "Stability").
void JacobiRates(const SubstepConsts& c, const int32_t* off, const int32_t* ent, const JacobiTerm* g, float* rate,
                 int begin, int end) {
    int i = begin;
#if DRAPE_BLOCKS
    const DF d;
    const DI di;
    const int n = static_cast<int>(hn::Lanes(d));
    const float* gf = reinterpret_cast<const float*>(g);
    for (; i + n <= end; i += n) {
        const VI row = hn::LoadU(di, off + i);
        const VI len = hn::Sub(hn::LoadU(di, off + i + 1), row);
        const int longest = hn::GetLane(hn::MaxOfLanes(di, len));
        VF s[6];
        for (VF& v : s) v = hn::Zero(d);
        for (int k = 0; k < longest; ++k) {
            const auto on_i = hn::Lt(hn::Set(di, k), len);
            const auto on = hn::RebindMask(d, on_i);
            // Lanes past their row read entry 0 (a valid term) and keep their sums.
            const VI e = hn::GatherIndex(di, ent, hn::IfThenElseZero(on_i, hn::Add(row, hn::Set(di, k))));
            const VI base = hn::ShiftLeft<2>(hn::ShiftRight<1>(e));  // 4 floats per term
            const VF nx = hn::GatherIndex(d, gf, base);
            const VF ny = hn::GatherIndex(d, gf, hn::Add(base, hn::Set(di, 1)));
            const VF nz = hn::GatherIndex(d, gf, hn::Add(base, hn::Set(di, 2)));
            const VF prod[6] = {hn::Mul(nx, nx), hn::Mul(ny, ny), hn::Mul(nz, nz),
                                hn::Mul(nx, ny), hn::Mul(nx, nz), hn::Mul(ny, nz)};
            for (int j = 0; j < 6; ++j) s[j] = hn::IfThenElse(on, hn::Add(s[j], prod[j]), s[j]);
        }
        // jacobi_rate: G^2, tr G^4, its fourth root, omega / bound.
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
        const auto some = hn::Gt(bound, hn::Zero(d));
        hn::StoreU(hn::IfThenElseZero(some, hn::Div(hn::Set(d, c.jacobi_scale), bound)), d, rate + i);
    }
#endif
    for (; i < end; ++i) rate[i] = gather_jacobi_rate(ent, off[i], off[i + 1], g, c.jacobi_scale);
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
HWY_EXPORT(JacobiTerms);
HWY_EXPORT(JacobiRates);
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

void jacobi_terms(const ConstraintArrays& k, const float* xw, JacobiTerm* g, int begin, int end) {
    HWY_DYNAMIC_DISPATCH(JacobiTerms)(k, xw, g, begin, end);
}

void jacobi_rates(const SubstepConsts& c, const Csr& adjacency, const JacobiTerm* g, float* rate, int begin,
                  int end) {
    if (adjacency.entries.empty()) {  // no terms: no directions, rate 0 (and no entry 0 to read)
        for (int i = begin; i < end; ++i) rate[i] = 0.0f;
        return;
    }
    HWY_DYNAMIC_DISPATCH(JacobiRates)(c, adjacency.offsets.data(), adjacency.entries.data(), g, rate, begin, end);
}

void jacobi_fractions(const ConstraintArrays& k, const float* rate, JacobiTerm* g, int begin, int end) {
    for (int c = begin; c < end; ++c) jacobi_scale_term(g[c], jacobi_fraction(rate[k.a[c]], rate[k.b[c]]));
}

void jacobi_apply(const Csr& adjacency, const JacobiTerm* g, const float* w, float* xw, int begin, int end) {
    // Scalar: a vector version with gathers measured slower (2.75 against 2.16 ns per
    // constraint on a 200x200 grid, AVX-512).
    const int32_t* off = adjacency.offsets.data();
    const int32_t* ent = adjacency.entries.data();
    for (int i = begin; i < end; ++i) {
        Vec3 x = get3(xw, i);
        x += gather_jacobi(ent, off[i], off[i + 1], g, w[i]);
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
