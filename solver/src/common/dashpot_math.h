// The drag's dashpot (SimParams::drag_damping), written once for every backend (CUDA compiles
// it as __host__ __device__). While a particle is held, each substep after the integrate:
//
//     V   = sum_i m_i v_i / sum_i m_i - g dt      over the free particles (inverse mass > 0),
//     v_a = (drag_anchor_step(anchor) - anchor) / dt,   the anchor's velocity this substep,
//     dv  = -f (V - v_a),   f = 1 - exp(-drag_damping dt),
//     x_i += s dv dt   for every free particle,  s = clamp(-2 V.dv / |dv|^2, 0, 1).
//
// s keeps the centre of mass's kinetic energy in the world frame from growing too
// (|V + s dv| <= |V|): the dashpot brakes a cloth that outruns the hand (the bounce past the
// anchor, the throw at release) but never pushes a cloth after it. With s = 1 always, a lift
// moved the whole sheet with the hand (dv up to 20 m/s^2 against g: the far edge of the lifted
// 60x60 cloth left the sphere, 0.49 m up half a second in, where the spring alone leaves it
// lying; docs/BENCHMARKS.md). A still anchor (v_a = 0) gives s = 1: the bounce is damped both
// ways; a cloth at rest (V = 0) is never moved.
//
// v_i is the integrate's velocity (the substep's start plus g dt: the g dt is taken off the
// mean, so a cloth hanging still is not held up). The held particle counts as one of the cloth's
// particles: the dashpot acts on the centre of mass of all that moves, the one the release must
// not throw (excluding it would change V by about 1/N and need the index in every chunk).
// Moving the predicted positions by the same vector is a velocity change of -f (V - v_a) for
// every particle, taken up by v = (x - p) / dt at the substep's end. It cannot deform the cloth
// (every difference x_i - x_j is kept) and in the anchor's frame it only removes energy: the
// kinetic energy there is M |V - v_a|^2 / 2 plus the motion about the centre of mass, and only
// the first changes, by (1 - s f)^2.
//
// The sum has one order on every backend and thread count: chunks of kDashpotChunk particles
// in index order, each summed by the fixed tree of dashpot_chunk_level (CUDA: one block per
// chunk, the tree in shared memory), then the chunks' sums in index order (dashpot_total: one
// thread on the GPU). No atomics, and the order does not depend on who sums which chunk.
#pragma once

#include "common/constraint_math.h"
#include "drape/math.h"

namespace drape {

/// Particles per chunk of the dashpot's sum (a power of two; CUDA's block for its sum).
constexpr int kDashpotChunk = 256;

/// A partial sum of the dashpot: sum m v (x, y, z) and sum m. Plain floats (no initializers),
/// so CUDA can keep an array of them in shared memory. 16 bytes: one float4.
struct alignas(16) DashpotSum {
    float x, y, z, m;  ///< sum of m v, then of m
};

/// The empty sum.
DRAPE_HD DashpotSum dashpot_zero() { return DashpotSum{0.0f, 0.0f, 0.0f, 0.0f}; }

/// One particle's term: m v, m with m = 1 / w; a pinned particle (w = 0) adds nothing.
DRAPE_HD DashpotSum dashpot_term(float w, Vec3 v) {
    if (w == 0.0f) return dashpot_zero();
    const float m = 1.0f / w;
    return DashpotSum{v.x * m, v.y * m, v.z * m, m};
}

/// a + b, component by component.
DRAPE_HD DashpotSum dashpot_add(DashpotSum a, DashpotSum b) {
    return DashpotSum{a.x + b.x, a.y + b.y, a.z + b.z, a.m + b.m};
}

/// Number of chunks of n particles.
DRAPE_HD int dashpot_chunks(int n) { return (n + kDashpotChunk - 1) / kDashpotChunk; }

/// One level of a chunk's tree: a[i] += a[i + half], for i < half. A chunk's kDashpotChunk
/// terms (zero past the last particle) summed by half = kDashpotChunk / 2, ..., 2, 1 leave the
/// chunk's sum in a[0].
DRAPE_HD void dashpot_chunk_level(DashpotSum* a, int i, int half) { a[i] = dashpot_add(a[i], a[i + half]); }

/// The chunks' sums in index order.
DRAPE_HD DashpotSum dashpot_total(const DashpotSum* chunks, int count) {
    DashpotSum s = dashpot_zero();
    for (int k = 0; k < count; ++k) s = dashpot_add(s, chunks[k]);
    return s;
}

/// The move of every free particle's predicted position: s dv dt (above), from the cloth's
/// sum, the held particle's inverse mass and the anchor before this substep's step toward the
/// target. Nothing when the held particle is pinned (the drag moves nothing), no particle is
/// free, or the change would speed the centre of mass up.
DRAPE_HD Vec3 dashpot_shift(const SubstepConsts& c, DashpotSum total, float held_w, Vec3 anchor, Vec3 target) {
    if (held_w == 0.0f || !(total.m > 0.0f)) return Vec3{0.0f, 0.0f, 0.0f};
    const Vec3 mean{total.x / total.m - c.gravity_dt.x, total.y / total.m - c.gravity_dt.y,
                    total.z / total.m - c.gravity_dt.z};
    const Vec3 anchor_v = (drag_anchor_step(c, anchor, target) - anchor) * c.inv_dt;
    const Vec3 dv = (mean - anchor_v) * (-c.drag_damping);
    const float dd = dot(dv, dv), vd = dot(mean, dv);
    if (!(dd > 0.0f) || !(vd < 0.0f)) return Vec3{0.0f, 0.0f, 0.0f};
    const float brake = -2.0f * vd / dd;
    return dv * ((brake < 1.0f ? brake : 1.0f) * c.dt);
}

/// The sum of one chunk of particles [begin, min(begin + kDashpotChunk, n)) from 4-float
/// velocity rows (xyz used) and inverse masses, by the tree above (the CPU's and the oracle's;
/// CUDA runs the same levels across a block).
template <class VelocityAt, class InverseMassAt>
DashpotSum dashpot_chunk_sum(int begin, int n, VelocityAt velocity, InverseMassAt inv_mass) {
    DashpotSum a[kDashpotChunk];
    for (int t = 0; t < kDashpotChunk; ++t) {
        const int i = begin + t;
        a[t] = i < n ? dashpot_term(inv_mass(i), velocity(i)) : dashpot_zero();
    }
    for (int half = kDashpotChunk / 2; half > 0; half /= 2)
        for (int t = 0; t < half; ++t) dashpot_chunk_level(a, t, half);
    return a[0];
}

}  // namespace drape
