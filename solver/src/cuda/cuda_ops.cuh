// Per-item device functions of a substep, one per kind of work item (a particle to integrate,
// a constraint to solve, a particle to gather for, a vertex normal). The kernels only map
// threads to items; the formulas themselves are in common/constraint_math.h, shared with the
// CPU backends. Positions are read with plain loads, never the non-coherent path: other
// threads of the same launch write particles that a later launch reads.
#pragma once

#include "cuda/cuda_kernels.h"

namespace drape {
namespace cuda {

/// xyz of a float4.
__device__ __forceinline__ Vec3 xyz(float4 a) { return Vec3{a.x, a.y, a.z}; }
/// float4 from a Vec3 and a w.
__device__ __forceinline__ float4 with_w(Vec3 a, float w) { return make_float4(a.x, a.y, a.z, w); }

/// One constraint in a single 16-byte load (constraints never change during a step).
__device__ __forceinline__ DistanceConstraint load_constraint(const DistanceConstraint* cons, int k) {
    int4 raw = __ldg(reinterpret_cast<const int4*>(cons) + k);
    DistanceConstraint c;
    c.a = raw.x;
    c.b = raw.y;
    c.rest = __int_as_float(raw.z);
    c.type = static_cast<ConstraintType>(raw.w);
    return c;
}

/// Integrate + collide one particle (optionally finishing the previous substep's velocity first).
__device__ __forceinline__ void integrate_at(const SubstepConsts& c, float4* x, float4* v, float4* prev, bool fold) {
    float4 xi = *x;
    Vec3 p0 = xyz(xi);
    Vec3 vel = xyz(*v);
    if (fold) vel = finish_substep(c, xi.w, p0, xyz(*prev));
    Vec3 p;
    integrate_particle(c, xi.w, p0, vel, p);
    *x = with_w(p0, xi.w);
    *prev = with_w(p, 0.0f);
    *v = with_w(vel, 0.0f);
}

/// End of a substep for one particle (finish_substep: surfaces, then v = (x - prev) / dt).
__device__ __forceinline__ void velocity_at(const SubstepConsts& c, float4* x, float4* v, const float4* prev) {
    float4 xi = *x;
    Vec3 p = xyz(xi);
    *v = with_w(finish_substep(c, xi.w, p, xyz(*prev)), 0.0f);
    *x = with_w(p, xi.w);
}

/// Gauss-Seidel update of one constraint (its colour shares no particle with it).
__device__ __forceinline__ void independent_at(const SubstepConsts& c, const DistanceConstraint& con, float4* pa,
                                               float4* pb) {
    float4 a = *pa;
    float4 b = *pb;
    Vec3 g = distance_correction(xyz(a), xyz(b), a.w, b.w, con.rest, c.alpha[static_cast<int>(con.type)]);
    *pa = with_w(xyz(a) + a.w * g, a.w);
    *pb = with_w(xyz(b) - b.w * g, b.w);
}

/// Jacobi term of one constraint (positions only read).
__device__ __forceinline__ JacobiTerm jacobi_correction_at(const SubstepConsts& c, const DistanceConstraint& con,
                                                           const float4* pa, const float4* pb) {
    float4 a = *pa;
    float4 b = *pb;
    return jacobi_term(xyz(a), xyz(b), a.w, b.w, con.rest, c.alpha[static_cast<int>(con.type)]);
}

/// Jacobi rate of particle i from its terms' directions in ascending entry order.
__device__ __forceinline__ void jacobi_rate_at(const SubstepConsts& c, const int32_t* offsets, const int32_t* entries,
                                               const JacobiTerm* g, int i, float* rate) {
    rate[i] = gather_jacobi_rate(entries, offsets[i], offsets[i + 1], g, c.jacobi_scale);
}

/// Jacobi fraction of one constraint folded into its term (jacobi_scale_term).
__device__ __forceinline__ void jacobi_fraction_at(const DistanceConstraint& con, const float* rate, JacobiTerm* g) {
    jacobi_scale_term(*g, jacobi_fraction(rate[con.a], rate[con.b]));
}

/// Jacobi gather for particle i: its scaled terms in ascending entry order. Every particle is
/// updated, touched or not (x + 0), exactly as the serial backend does: that turns a -0
/// coordinate into +0, and bitwise equality needs the same.
__device__ __forceinline__ void jacobi_gather_at(const int32_t* offsets, const int32_t* entries, const JacobiTerm* g,
                                                 int i, float4* x) {
    float4 xi = *x;
    Vec3 move = gather_jacobi(entries, offsets[i], offsets[i + 1], g, xi.w);
    *x = with_w(xyz(xi) + move, xi.w);
}

/// Vertex normal of i from its triangles (ascending); `pos(p)` points at particle p.
template <class Pos>
__device__ __forceinline__ Vec3 vertex_normal(const DeviceView& d, int i, Pos pos) {
    Vec3 n{0.0f, 0.0f, 0.0f};
    int end = d.vt_offsets[i + 1];
    for (int k = d.vt_offsets[i]; k < end; ++k) {
        Triangle t = d.tris[d.vt_entries[k]];
        n += face_normal(xyz(*pos(t.v[0])), xyz(*pos(t.v[1])), xyz(*pos(t.v[2])));
    }
    return finish_normal(n);
}

// Global-memory forms used by the kernels.

/// Integrate particle i in global memory.
__device__ __forceinline__ void integrate_item(const DeviceView& d, const SubstepConsts& c, int i, bool fold) {
    integrate_at(c, d.x + i, d.v + i, d.prev + i, fold);
}
/// Velocity of particle i in global memory.
__device__ __forceinline__ void velocity_item(const DeviceView& d, const SubstepConsts& c, int i) {
    velocity_at(c, d.x + i, d.v + i, d.prev + i);
}
/// Independent update of plan constraint k in global memory.
__device__ __forceinline__ void independent_item(const DeviceView& d, const SubstepConsts& c, int k) {
    DistanceConstraint con = load_constraint(d.cons, k);
    independent_at(c, con, d.x + con.a, d.x + con.b);
}
/// Jacobi term of plan constraint k into d.g[k].
__device__ __forceinline__ void jacobi_correction_item(const DeviceView& d, const SubstepConsts& c, int k) {
    DistanceConstraint con = load_constraint(d.cons, k);
    d.g[k] = jacobi_correction_at(c, con, d.x + con.a, d.x + con.b);
}
/// Jacobi rate of particle i into d.rate[i].
__device__ __forceinline__ void jacobi_rate_item(const DeviceView& d, const SubstepConsts& c, const int32_t* offsets,
                                                 const int32_t* entries, int i) {
    jacobi_rate_at(c, offsets, entries, d.g, i, d.rate);
}
/// Jacobi fraction of plan constraint k folded into d.g[k].
__device__ __forceinline__ void jacobi_fraction_item(const DeviceView& d, int k) {
    jacobi_fraction_at(load_constraint(d.cons, k), d.rate, d.g + k);
}
/// Jacobi gather of particle i in global memory.
__device__ __forceinline__ void jacobi_gather_item(const DeviceView& d, const int32_t* offsets,
                                                   const int32_t* entries, int i) {
    jacobi_gather_at(offsets, entries, d.g, i, d.x + i);
}
/// Air force of triangle t's vertices into d.tri_force[t], from the predicted positions and
/// velocities and the wind d.inputs[0].
__device__ __forceinline__ void air_triangle_item(const DeviceView& d, const AirConsts& c, int t) {
    const Triangle tr = d.tris[t];
    const int a = tr.v[0], b = tr.v[1], e = tr.v[2];
    d.tri_force[t] = air_vertex_force(c, xyz(d.x[a]), xyz(d.x[b]), xyz(d.x[e]), xyz(d.v[a]), xyz(d.v[b]),
                                      xyz(d.v[e]), xyz(d.inputs[0]));
}
/// Air move of particle i: its triangles' forces in ascending order (pinned particles stay).
__device__ __forceinline__ void air_particle_item(const DeviceView& d, const AirConsts& c, int i) {
    const float4 xi = d.x[i];
    if (xi.w == 0.0f) return;
    Vec3 sum{0.0f, 0.0f, 0.0f};
    const int end = d.vt_offsets[i + 1];
    for (int k = d.vt_offsets[i]; k < end; ++k) sum += d.tri_force[d.vt_entries[k]];
    d.x[i] = with_w(xyz(xi) + air_move(c, xi.w, sum), xi.w);
}
/// The drag: its anchor a substep on toward the target d.inputs[1], then the attachment of
/// particle i toward the anchor (one thread: the anchor is read and written here only).
__device__ __forceinline__ void attach_item(const DeviceView& d, const SubstepConsts& c, int i) {
    const Vec3 anchor = drag_anchor_step(c, xyz(*d.drag_anchor), xyz(d.inputs[1]));
    *d.drag_anchor = make_float4(anchor.x, anchor.y, anchor.z, 0.0f);
    const float4 xi = d.x[i];
    d.x[i] = with_w(attachment_position(c, xyz(xi), xi.w, anchor), xi.w);
}
/// The tether of particle i: back within its reach of its pin (the pin, inverse mass 0, is
/// written by no thread of this kernel), the reach tightened.
__device__ __forceinline__ void tether_item(const DeviceView& d, int i) {
    const int k = d.tether_pin[i];
    if (k < 0) return;
    const float4 xi = d.x[i];
    float reach = d.tether_reach[i];
    const float before = reach;
    d.x[i] = with_w(tether_position(xyz(xi), xyz(d.x[k]), d.tether_rest[i], reach), xi.w);
    if (reach != before) d.tether_reach[i] = reach;
}
/// Normal of particle i in global memory (after every particle's last finish_substep).
__device__ __forceinline__ void normal_item(const DeviceView& d, int i) {
    d.normals[i] = vertex_normal(d, i, [&](int p) { return d.x + p; });
}

}  // namespace cuda
}  // namespace drape
