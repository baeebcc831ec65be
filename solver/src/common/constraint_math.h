// The per-particle and per-constraint formulas of a substep, written once and included by
// every backend (CUDA compiles them as __host__ __device__). Backends differ only in how
// they loop over particles and constraints, never in the arithmetic.
#pragma once

#include <cmath>

#include "drape/math.h"
#include "drape/model.h"
#include "drape/params.h"
#include "drape/tunables.h"

namespace drape {

/// A collider the integrate resolves (ColliderResolve::BeforeSolve, in scene_colliders order):
/// a sphere or a plane, as the substep's constants carry it (a kernel argument on the GPU).
struct IntegrateCollider {
    int32_t type = 0;     ///< ColliderType::Sphere or ColliderType::Plane
    Vec3 center;          ///< sphere: centre; plane: y is its height (m)
    float radius = 0.0f;  ///< sphere: radius (m)
    float reach = 0.0f;   ///< sphere: radius + thickness; plane: height + thickness (m)
};

/// Substep constants derived from SimParams once per step.
struct SubstepConsts {
    Vec3 gravity_dt;                          ///< g * dt
    float dt = 0.0f;                          ///< substep length
    float inv_dt = 0.0f;                      ///< 1 / dt
    float alpha[kNumConstraintTypes] = {0, 0, 0};  ///< compliance / dt^2 per type
    float jacobi_scale = 0.0f;                ///< omega of the Jacobi pass (jacobi_rate)
    int num_integrate_colliders = 0;          ///< entries of integrate_colliders in use
    /// The colliders resolved before the solve, in list order (the scene's sphere first and its
    /// ground last: scene_colliders).
    IntegrateCollider integrate_colliders[kMaxIntegrateColliders];
    float friction = 0.0f;                    ///< blend factor toward p
    float drag_alpha = 0.0f;                  ///< the drag attachment's compliance / dt^2
    float drag_reach = 0.0f;                  ///< how far the drag's anchor moves per substep (m)
    /// Fraction of the cloth's velocity relative to the drag's anchor the dashpot removes per
    /// substep: 1 - exp(-drag_damping dt) (common/dashpot_math.h).
    float drag_damping = 0.0f;
};

/// Fills c.integrate_colliders from the scene's colliders resolved before the solve
/// (scene_colliders.cpp; validate_params bounds their number).
void set_integrate_colliders(const SimParams& p, SubstepConsts& c);

/// Precomputes the substep constants.
inline SubstepConsts make_substep_consts(const SimParams& p) {
    SubstepConsts c;
    c.dt = p.sdt();
    c.inv_dt = 1.0f / c.dt;
    c.gravity_dt = p.gravity * c.dt;
    for (int t = 0; t < kNumConstraintTypes; ++t) c.alpha[t] = p.compliance[t] / (c.dt * c.dt);
    c.jacobi_scale = p.jacobi_scale;
    set_integrate_colliders(p, c);
    c.friction = p.friction;
    c.drag_alpha = p.drag_compliance / (c.dt * c.dt);
    c.drag_reach = p.drag_speed * c.dt;
    c.drag_damping = 1.0f - std::exp(-p.drag_damping * c.dt);  // on the host only: every backend the same bits
    return c;
}

/// True for a sphere of the integrate's colliders (else a plane).
DRAPE_HD bool is_sphere(const IntegrateCollider& s) { return s.type == static_cast<int32_t>(ColliderType::Sphere); }

/// Integrate one particle and resolve its collisions. `prev` receives the start position.
/// Pinned particles (w = 0) neither move nor collide.
///
/// The colliders resolved before the solve have the seed's response, not collide_particle's
/// (collider_math.h; at the same place in the substep the latter gives other bits for most
/// contacts). After the friction blend a sphere always sets x = c + d (R / |d|) (R = radius +
/// thickness), where collide_particle pushes x += n (reach - phi) and only while still inside;
/// a plane sets y = height + thickness exactly; and finish_substep adds a second, frictionless
/// response after the solve (onto the bare radius, or the plane itself).
DRAPE_HD void integrate_particle(const SubstepConsts& c, float w, Vec3& x, Vec3& v, Vec3& prev) {
    prev = x;
    if (w == 0.0f) return;
    v += c.gravity_dt;
    x += v * c.dt;
    // A fixed bound as well: the GPU unrolls the loop and reads the kernel argument in place.
    for (int k = 0; k < kMaxIntegrateColliders && k < c.num_integrate_colliders; ++k) {
        const IntegrateCollider& s = c.integrate_colliders[k];
        if (is_sphere(s)) {
            Vec3 d = x - s.center;
            float len = length(d);
            if (len < s.reach) {
                // Friction: pull back toward where the particle came from, then project out.
                x = x * (1.0f - c.friction) + prev * c.friction;
                d = x - s.center;
                len = length(d);
                if (len > kMinConstraintLength) x = s.center + d * (s.reach / len);
            }
        } else if (x.y < s.reach) {
            x = x * (1.0f - c.friction) + prev * c.friction;
            x.y = s.reach;
        }
    }
}

/// Velocity from the substep's displacement.
DRAPE_HD Vec3 substep_velocity(const SubstepConsts& c, Vec3 x, Vec3 prev) {
    return (x - prev) * c.inv_dt;
}

/// End of a substep for one particle: one the solve has pulled inside a sphere or below a
/// plane of the integrate's colliders itself (deeper than the collision thickness) goes back
/// onto that surface, then v = (x - prev) / dt. Those collisions are resolved before the solve
/// (integrate_particle); without this a drag pulls neighbours through the sphere. A drape that
/// never goes that deep keeps its bits. Pinned particles (w = 0) neither move nor collide.
DRAPE_HD Vec3 finish_substep(const SubstepConsts& c, float w, Vec3& x, Vec3 prev) {
    if (w != 0.0f) {
        for (int k = 0; k < kMaxIntegrateColliders && k < c.num_integrate_colliders; ++k) {
            const IntegrateCollider& s = c.integrate_colliders[k];
            if (is_sphere(s)) {
                Vec3 d = x - s.center;
                float len = length(d);
                if (len < s.radius && len > kMinConstraintLength) x = s.center + d * (s.radius / len);
            } else if (x.y < s.center.y) {
                x.y = s.center.y;
            }
        }
    }
    return substep_velocity(c, x, prev);
}

/// XPBD distance constraint with the multiplier starting at 0: returns g = dlambda * n with
/// n = (x_a - x_b) / |x_a - x_b|, so particle a moves by +w_a g and b by -w_b g.
/// Zero length or w_a + w_b + alpha = 0 give g = 0 (no NaN).
DRAPE_HD Vec3 distance_correction(Vec3 xa, Vec3 xb, float wa, float wb, float rest, float alpha) {
    Vec3 d = xa - xb;
    float len = length(d);
    float wsum = wa + wb + alpha;
    if (len < kMinConstraintLength || wsum == 0.0f) return Vec3{0.0f, 0.0f, 0.0f};
    float dlambda = -(len - rest) / wsum;
    return d * (dlambda / len);
}

/// The drag's attachment: a zero-length XPBD distance constraint from a particle (inverse
/// mass w, the target immovable) to `target`, multiplier starting at 0. Returns the particle's
/// new position: it moves w / (w + alpha) of the way (alpha = compliance / dt^2). A pinned
/// particle (w = 0) stays.
DRAPE_HD Vec3 attachment_position(const SubstepConsts& c, Vec3 x, float w, Vec3 target) {
    return x + w * distance_correction(x, target, w, 0.0f, 0.0f, c.drag_alpha);
}

/// The drag's anchor one substep on: toward `target` by at most drag_reach, onto it when
/// nearer. The attachment then pulls toward the anchor, so a target that jumps is followed at
/// SimParams::drag_speed and the held particle is never yanked toward it.
DRAPE_HD Vec3 drag_anchor_step(const SubstepConsts& c, Vec3 anchor, Vec3 target) {
    const Vec3 d = target - anchor;
    const float len = length(d);
    if (len <= c.drag_reach) return target;
    return anchor + d * (c.drag_reach / len);
}

/// Face normal (area-weighted, unnormalised) of a triangle.
DRAPE_HD Vec3 face_normal(Vec3 a, Vec3 b, Vec3 c) { return cross(b - a, c - a); }

/// Normalises an accumulated vertex normal; a degenerate one becomes +y.
DRAPE_HD Vec3 finish_normal(Vec3 n) {
    float len = length(n);
    if (!(len > 0.0f)) return Vec3{0.0f, 1.0f, 0.0f};
    return n * (1.0f / len);
}

// Jacobi passes. Every constraint c of the pass computes, from the same positions, its unit
// direction n_c and multiplier step dlambda_c (jacobi_term). Each particle i bounds how much
// its constraints can overlap, b_i = (tr G_i^4)^(1/4) >= lambda_max(G_i), G_i = sum n_c n_c^T
// over its constraints in the pass, and takes the rate r_i = omega / b_i (jacobi_rate). Both
// ends of c then move by the same fraction s_c = min(r_a, r_b) of their XPBD correction
// (jacobi_scale_term folds it into dlambda_c, then gather_jacobi sums per particle):
//
//     dx_a += s_c w_a dlambda_c n_c,   dx_b -= s_c w_b dlambda_c n_c.
//
// Equal fractions at both ends keep linear momentum (m_a dx_a + m_b dx_b = 0); a per-particle
// scale does not, and a cloth resting on the ground crawls away (docs/BENCHMARKS.md).
// Why it cannot diverge: linearised, a substep maps the error e of the predicted positions to
// (I - S) e with S = sum_c s_c w-weighted projections. By Cauchy-Schwarz
// (n.(e_a - e_b))^2 / (w_a + w_b) <= (n.e_a)^2 / w_a + (n.e_b)^2 / w_b, so in the mass metric
// S <= max_i lambda_max(sum_c s_c n_c n_c^T) <= max_i r_i b_i = omega, whatever the mesh
// (slivers, needles, hubs of any valence, any masses). The velocity update makes the substep
// recurrence e' = (I - S)(2e - e_prev), stable iff every eigenvalue of I - S lies in
// [-1/3, 1]: omega <= 4/3 (tunables.h kMaxJacobiScale keeps a margin). The seed's
// x += s * sum has no b_i: s * lambda_max above 4/3 diverges (a grid at s >= 0.3; slivers,
// hubs and drags at 0.2). (tr G^4)^(1/4) needs only + * and sqrt, so every backend computes
// the same bits; it is within 2^(1/4) of lambda_max for a flat cloth.

/// One constraint's share of a Jacobi pass. 16 bytes: one float4 on the GPU.
struct alignas(16) JacobiTerm {
    Vec3 n;                ///< unit direction (x_a - x_b) / |x_a - x_b|; 0 when degenerate
    float dlambda = 0.0f;  ///< a moves by +s w_a dlambda n, b by -s w_b dlambda n
};

/// The Jacobi term of a distance constraint (multiplier starting at 0, as
/// distance_correction). Zero length or w_a + w_b + alpha = 0 give n = 0, dlambda = 0.
DRAPE_HD JacobiTerm jacobi_term(Vec3 xa, Vec3 xb, float wa, float wb, float rest, float alpha) {
    Vec3 d = xa - xb;
    float len = length(d);
    float wsum = wa + wb + alpha;
    JacobiTerm t;
    if (len < kMinConstraintLength || wsum == 0.0f) return t;
    t.n = d * (1.0f / len);
    t.dlambda = -(len - rest) / wsum;
    return t;
}

/// The Gram matrix G = sum n n^T of a particle's constraint directions (xx yy zz xy xz yz).
struct JacobiGram {
    float g[6] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};  ///< the six distinct entries
};

/// Adds one direction to G.
DRAPE_HD void gram_add(JacobiGram& s, Vec3 n) {
    s.g[0] += n.x * n.x;
    s.g[1] += n.y * n.y;
    s.g[2] += n.z * n.z;
    s.g[3] += n.x * n.y;
    s.g[4] += n.x * n.z;
    s.g[5] += n.y * n.z;
}

/// The particle's rate omega / (tr G^4)^(1/4) (0 without directions).
DRAPE_HD float jacobi_rate(const JacobiGram& s, float omega) {
    const float a = s.g[0], b = s.g[1], c = s.g[2], xy = s.g[3], xz = s.g[4], yz = s.g[5];
    // G^2 (symmetric); tr G^4 = |G^2|_F^2.
    const float q0 = a * a + xy * xy + xz * xz, q1 = xy * xy + b * b + yz * yz, q2 = xz * xz + yz * yz + c * c;
    const float q3 = a * xy + xy * b + xz * yz, q4 = a * xz + xy * yz + xz * c, q5 = xy * xz + b * yz + yz * c;
    const float tr4 = q0 * q0 + q1 * q1 + q2 * q2 + 2.0f * (q3 * q3 + q4 * q4 + q5 * q5);
    const float bound = sqrtf(sqrtf(tr4));
    return bound > 0.0f ? omega / bound : 0.0f;
}

/// Rate of one particle from its CSR row: its directions in entry order (ascending), the order
/// a serial scatter over constraints adds them in.
DRAPE_HD float gather_jacobi_rate(const int32_t* entries, int begin, int end, const JacobiTerm* terms,
                                  float omega) {
    JacobiGram s;
    for (int k = begin; k < end; ++k) gram_add(s, terms[entries[k] >> 1].n);
    return jacobi_rate(s, omega);
}

/// The smaller of two rates: the fraction both ends of a constraint move by.
DRAPE_HD float jacobi_fraction(float ra, float rb) { return ra < rb ? ra : rb; }

/// Scales a term's multiplier step by its fraction (before the gather).
DRAPE_HD void jacobi_scale_term(JacobiTerm& t, float fraction) { t.dlambda = fraction * t.dlambda; }

/// Adds one scaled term's move of a particle (inverse mass w) to `d`, negated when the
/// particle is the constraint's b.
DRAPE_HD void jacobi_add(Vec3& d, const JacobiTerm& t, float w, bool b_side) {
    Vec3 c = t.n * (w * t.dlambda);
    if (b_side) d -= c; else d += c;
}

/// Move of one particle (inverse mass w) over its CSR row of scaled terms, in entry order.
DRAPE_HD Vec3 gather_jacobi(const int32_t* entries, int begin, int end, const JacobiTerm* terms, float w) {
    Vec3 d{0.0f, 0.0f, 0.0f};
    for (int k = begin; k < end; ++k) {
        const int e = entries[k];
        jacobi_add(d, terms[e >> 1], w, (e & 1) != 0);
    }
    return d;
}

}  // namespace drape
