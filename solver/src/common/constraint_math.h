// The per-particle and per-constraint formulas of a substep, written once and included by
// every backend (CUDA compiles them as __host__ __device__). Backends differ only in how
// they loop over particles and constraints, never in the arithmetic.
#pragma once

#include "drape/math.h"
#include "drape/model.h"
#include "drape/params.h"
#include "drape/tunables.h"

namespace drape {

#ifndef __CUDACC__
inline int g_proto_variant = 0;   // PROTOTYPE: 0 cap, 1 plain, 2 average, 3 per-constraint
inline float g_proto_guard = 0.0f;  // PROTOTYPE: skip when len < guard * rest
inline float g_proto_gs = 1.0f;
inline int g_proto_sym = 0;
#endif
/// Substep constants derived from SimParams once per step.
struct SubstepConsts {
    Vec3 gravity_dt;                          ///< g * dt
    float dt = 0.0f;                          ///< substep length
    float inv_dt = 0.0f;                      ///< 1 / dt
    float alpha[kNumConstraintTypes] = {0, 0, 0};  ///< compliance / dt^2 per type
    float jacobi_scale = 0.0f;                ///< s
    int sphere = 0;                           ///< sphere collision on
    Vec3 sphere_center;                       ///< m
    float sphere_reach = 0.0f;                ///< radius + thickness
    int ground = 0;                           ///< ground collision on
    float ground_y = 0.0f;                    ///< thickness above y = 0
    float friction = 0.0f;                    ///< blend factor toward p
};

/// Precomputes the substep constants.
inline SubstepConsts make_substep_consts(const SimParams& p) {
    SubstepConsts c;
    c.dt = p.sdt();
    c.inv_dt = 1.0f / c.dt;
    c.gravity_dt = p.gravity * c.dt;
    for (int t = 0; t < kNumConstraintTypes; ++t) c.alpha[t] = p.compliance[t] / (c.dt * c.dt);
    c.jacobi_scale = p.jacobi_scale;
    c.sphere = p.sphere ? 1 : 0;
    c.sphere_center = p.sphere_center;
    c.sphere_reach = p.sphere_radius + p.thickness;
    c.ground = p.ground ? 1 : 0;
    c.ground_y = p.thickness;
    c.friction = p.friction;
    return c;
}

/// Integrate one particle and resolve its collisions. `prev` receives the start position.
/// Pinned particles (w = 0) neither move nor collide.
DRAPE_HD void integrate_particle(const SubstepConsts& c, float w, Vec3& x, Vec3& v, Vec3& prev) {
    prev = x;
    if (w == 0.0f) return;
    v += c.gravity_dt;
    x += v * c.dt;
    if (c.sphere) {
        Vec3 d = x - c.sphere_center;
        float len = length(d);
        if (len < c.sphere_reach) {
            // Friction: pull back toward where the particle came from, then project out.
            x = x * (1.0f - c.friction) + prev * c.friction;
            d = x - c.sphere_center;
            len = length(d);
            if (len > kMinConstraintLength) x = c.sphere_center + d * (c.sphere_reach / len);
        }
    }
    if (c.ground && x.y < c.ground_y) {
        x = x * (1.0f - c.friction) + prev * c.friction;
        x.y = c.ground_y;
    }
}

/// Velocity from the substep's displacement.
DRAPE_HD Vec3 substep_velocity(const SubstepConsts& c, Vec3 x, Vec3 prev) {
    return (x - prev) * c.inv_dt;
}

/// XPBD distance constraint with the multiplier starting at 0: returns g = dlambda * n with
/// n = (x_a - x_b) / |x_a - x_b|, so particle a moves by +w_a g and b by -w_b g.
/// Zero length or w_a + w_b + alpha = 0 give g = 0 (no NaN).
DRAPE_HD Vec3 distance_correction(Vec3 xa, Vec3 xb, float wa, float wb, float rest, float alpha) {
    Vec3 d = xa - xb;
    float len = length(d);
    float wsum = wa + wb + alpha;
    if (len < kMinConstraintLength || wsum == 0.0f) return Vec3{0.0f, 0.0f, 0.0f};
#ifndef __CUDACC__
    if (len < g_proto_guard * rest) return Vec3{0.0f, 0.0f, 0.0f};
#endif
    float dlambda = -(len - rest) / wsum;
    return d * (dlambda / len);
}

/// Face normal (area-weighted, unnormalised) of a triangle.
DRAPE_HD Vec3 face_normal(Vec3 a, Vec3 b, Vec3 c) { return cross(b - a, c - a); }

/// Normalises an accumulated vertex normal; a degenerate one becomes +y.
DRAPE_HD Vec3 finish_normal(Vec3 n) {
    float len = length(n);
    if (!(len > 0.0f)) return Vec3{0.0f, 1.0f, 0.0f};
    return n * (1.0f / len);
}

/// Jacobi scale of a particle with `count` corrections in the pass: s up to
/// kJacobiFullValence, then s * kJacobiFullValence / count (see tunables.h).
DRAPE_HD float jacobi_particle_scale(float s, int count) {
#ifndef __CUDACC__
    if (g_proto_variant == 1) return s;
    if (g_proto_variant == 2) return count > 0 ? s / static_cast<float>(count) : s;
    if (g_proto_variant == 3) return 1.0f;
#endif
    return count > kJacobiFullValence ? s * (static_cast<float>(kJacobiFullValence) / static_cast<float>(count)) : s;
}

/// Jacobi gather for one particle over its CSR row: sum of +-w * g_c in entry order
/// (ascending), the order a serial scatter over constraints would add them.
DRAPE_HD Vec3 gather_jacobi(const int32_t* entries, int begin, int end, const Vec3* g, float w) {
    Vec3 d{0.0f, 0.0f, 0.0f};
    for (int k = begin; k < end; ++k) {
        int e = entries[k];
        Vec3 wg = w * g[e >> 1];
        if (e & 1) d -= wg; else d += wg;
    }
    return d;
}

}  // namespace drape
