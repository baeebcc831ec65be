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
#include <algorithm>
#include <cstdlib>

#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "cpu/cpu_kernels.h"
#include "cpu/simd_inl.h"

HWY_BEFORE_NAMESPACE();
namespace drape::cpu {
namespace HWY_NAMESPACE {

// x * (1 - f) + prev * f: the friction blend of integrate_particle.
HWY_INLINE V3 blend(const V3& x, VF one_minus_f, const V3& prev, VF f) {
    return add(mul(x, one_minus_f), mul(prev, f));
}

// A sphere of the integrate's colliders (integrate_particle) for a vector of particles.
HWY_INLINE V3 sphere_lanes(DF d, const IntegrateCollider& s, const V3& nx, VF omf, const V3& x0, VF f) {
    const V3 center = splat3(d, s.center);
    const VF reach = hn::Set(d, s.reach);
    const auto hit = hn::Lt(length(sub(nx, center)), reach);
    const V3 b = blend(nx, omf, x0, f);
    const V3 db = sub(b, center);
    const VF len = length(db);
    const auto out = hn::Gt(len, hn::Set(d, kMinConstraintLength));
    const V3 projected = add(center, mul(db, hn::Div(reach, len)));
    return select(hit, select(out, projected, b), nx);
}

// A plane of the integrate's colliders (integrate_particle) for a vector of particles.
HWY_INLINE V3 plane_lanes(DF d, const IntegrateCollider& s, const V3& nx, VF omf, const V3& x0, VF f) {
    const VF gy = hn::Set(d, s.reach);
    const auto low = hn::Lt(nx.y, gy);
    V3 b = blend(nx, omf, x0, f);
    b.y = gy;
    return select(low, b, nx);
}

// integrate_particle for a vector of particles; x0 is the start position (prev).
HWY_INLINE void integrate_lanes(DF d, const SubstepConsts& c, VF w, V3& x, V3& v) {
    const V3 x0 = x;
    const V3 nv = add(v, splat3(d, c.gravity_dt));
    V3 nx = add(x0, mul(nv, hn::Set(d, c.dt)));
    const VF f = hn::Set(d, c.friction);
    const VF omf = hn::Set(d, 1.0f - c.friction);
    for (int k = 0; k < c.num_integrate_colliders; ++k) {
        const IntegrateCollider& s = c.integrate_colliders[k];
        nx = is_sphere(s) ? sphere_lanes(d, s, nx, omf, x0, f) : plane_lanes(d, s, nx, omf, x0, f);
    }
    const auto moves = hn::Not(hn::Eq(w, hn::Zero(d)));  // w == 0: pinned, stays put
    x = select(moves, nx, x0);
    v = select(moves, nv, v);
}

// The surfaces of finish_substep for a vector of particles (before v = (x - prev) / dt).
HWY_INLINE void surfaces_lanes(DF d, const SubstepConsts& c, VF w, V3& x) {
    const auto moves = hn::Not(hn::Eq(w, hn::Zero(d)));
    for (int k = 0; k < c.num_integrate_colliders; ++k) {
        const IntegrateCollider& s = c.integrate_colliders[k];
        if (!is_sphere(s)) {
            const VF y = hn::Set(d, s.center.y);
            const auto low = hn::And(moves, hn::Lt(x.y, y));
            x.y = hn::IfThenElse(low, y, x.y);
            continue;
        }
        const V3 center = splat3(d, s.center);
        const V3 dd = sub(x, center);
        const VF d2 = hn::Add(hn::Add(hn::Mul(dd.x, dd.x), hn::Mul(dd.y, dd.y)), hn::Mul(dd.z, dd.z));
        // Almost always every lane is well outside: skip the square root and the division.
        // (The margin keeps every lane the exact test below could take.)
        const float r_margin = 1.001f * s.radius;
        if (hn::AllFalse(d, hn::And(moves, hn::Lt(d2, hn::Set(d, r_margin * r_margin))))) continue;
        const VF radius = hn::Set(d, s.radius);
        const VF len = hn::Sqrt(d2);  // length(dd)
        const auto inside = hn::And(hn::Lt(len, radius), hn::Gt(len, hn::Set(d, kMinConstraintLength)));
        x = select(hn::And(moves, inside), add(center, mul(dd, hn::Div(radius, len))), x);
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

#if DRAPE_BLOCKS
// One vector of constraints a[0..n), b, rest, alpha (of one color).
HWY_INLINE void colored_lanes(DF d, const int32_t* a, const int32_t* b, const float* rest, const float* alpha,
                              float* xw) {
    V3 xa, xb;
    VF wa, wb;
    load_particles(d, xw, a, xa, wa);
    load_particles(d, xw, b, xb, wb);
    const V3 g = correction_lanes(d, xa, xb, wa, wb, hn::LoadU(d, rest), hn::LoadU(d, alpha));
    store_particles(d, add(xa, mul(g, wa)), wa, xw, a);
    store_particles(d, sub(xb, mul(g, wb)), wb, xw, b);
}
#endif

void SolveColored(const ConstraintArrays& k, float* xw, int begin, int end) {
    int c = begin;
    // The lanes of one vector belong to one color, so their particles are distinct: loading
    // all of them before storing any gives what the serial loop gives one by one.
#if DRAPE_BLOCKS
    const DF d;
    const int n = static_cast<int>(hn::Lanes(d));
    for (; c + n <= end; c += n) colored_lanes(d, k.a + c, k.b + c, k.rest + c, k.alpha + c, xw);
    // A tail of a quarter vector or more: one vector, its empty lanes copies of the last
    // constraint. A copy loads the same positions, computes the same move and stores the same
    // floats as the lane it copies, so the result is that of each constraint solved once.
    // (Tiled passes end a range per tile color, so tails are frequent there.)
    if (4 * (end - c) >= n) {
        constexpr size_t kLanes = hn::MaxLanes(DF());
        HWY_ALIGN int32_t a[kLanes], b[kLanes];
        HWY_ALIGN float rest[kLanes], alpha[kLanes];
        for (int i = 0; i < n; ++i) {
            const int q = std::min(c + i, end - 1);
            a[i] = k.a[q];
            b[i] = k.b[q];
            rest[i] = k.rest[q];
            alpha[i] = k.alpha[q];
        }
        colored_lanes(d, a, b, rest, alpha, xw);
        c = end;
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

void SolveTiled(const ConstraintArrays& k, const TileArrays& t, float* xw, int first, int last) {
    for (int tile = first; tile < last; ++tile)
        for (int s = t.tile_segments[tile]; s < t.tile_segments[tile + 1]; ++s)
            SolveColored(k, xw, t.segment_begin[s], t.segment_begin[s + 1]);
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
HWY_EXPORT(SolveTiled);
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

void solve_tiled(const ConstraintArrays& k, const TileArrays& t, float* xw, int first, int last) {
    HWY_DYNAMIC_DISPATCH(SolveTiled)(k, t, xw, first, last);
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
