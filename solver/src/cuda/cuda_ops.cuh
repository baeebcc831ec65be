// Per-item device functions of a substep, shared by the per-stage kernels and the persistent
// kernel so both run exactly the same arithmetic (the formulas themselves are in
// common/constraint_math.h). Positions are read with plain loads (never the non-coherent
// path): in the persistent kernel other blocks write them between barriers.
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

/// Integrate + collide particle i (optionally finishing the previous substep's velocity first).
__device__ __forceinline__ void integrate_item(const DeviceView& d, const SubstepConsts& c, int i, bool fold) {
    float4 xi = d.x[i];
    Vec3 x = xyz(xi);
    Vec3 v = xyz(d.v[i]);
    if (fold) v = substep_velocity(c, x, xyz(d.prev[i]));
    Vec3 p;
    integrate_particle(c, xi.w, x, v, p);
    d.x[i] = with_w(x, xi.w);
    d.prev[i] = with_w(p, 0.0f);
    d.v[i] = with_w(v, 0.0f);
}

/// v = (x - prev) / dt for particle i.
__device__ __forceinline__ void velocity_item(const DeviceView& d, const SubstepConsts& c, int i) {
    d.v[i] = with_w(substep_velocity(c, xyz(d.x[i]), xyz(d.prev[i])), 0.0f);
}

/// Gauss-Seidel update of plan constraint k (its colour shares no particle with it).
__device__ __forceinline__ void independent_item(const DeviceView& d, const SubstepConsts& c, int k) {
    DistanceConstraint con = load_constraint(d.cons, k);
    float4 a = d.x[con.a];
    float4 b = d.x[con.b];
    Vec3 g = distance_correction(xyz(a), xyz(b), a.w, b.w, con.rest, c.alpha[static_cast<int>(con.type)]);
    d.x[con.a] = with_w(xyz(a) + a.w * g, a.w);
    d.x[con.b] = with_w(xyz(b) - b.w * g, b.w);
}

/// Jacobi correction of plan constraint k into d.g[k] (positions only read).
__device__ __forceinline__ void jacobi_correction_item(const DeviceView& d, const SubstepConsts& c, int k) {
    DistanceConstraint con = load_constraint(d.cons, k);
    float4 a = d.x[con.a];
    float4 b = d.x[con.b];
    d.g[k] = distance_correction(xyz(a), xyz(b), a.w, b.w, con.rest, c.alpha[static_cast<int>(con.type)]);
}

/// Jacobi gather for particle i: its corrections in ascending entry order, scaled by s.
__device__ __forceinline__ void jacobi_gather_item(const DeviceView& d, const SubstepConsts& c,
                                                   const int32_t* offsets, const int32_t* entries, int i) {
    // Every particle is updated, touched or not (x + s * 0), exactly as the serial backend
    // does: it turns a -0 coordinate into +0, and bitwise equality needs the same.
    float4 xi = d.x[i];
    Vec3 sum = gather_jacobi(entries, offsets[i], offsets[i + 1], d.g, xi.w);
    d.x[i] = with_w(xyz(xi) + c.jacobi_scale * sum, xi.w);
}

/// Vertex normal of i from its triangles (ascending), and optionally its velocity.
__device__ __forceinline__ void normal_item(const DeviceView& d, const SubstepConsts& c, int i, bool velocity) {
    Vec3 n{0.0f, 0.0f, 0.0f};
    int end = d.vt_offsets[i + 1];
    for (int k = d.vt_offsets[i]; k < end; ++k) {
        Triangle t = d.tris[d.vt_entries[k]];
        n += face_normal(xyz(d.x[t.v[0]]), xyz(d.x[t.v[1]]), xyz(d.x[t.v[2]]));
    }
    d.normals[i] = finish_normal(n);
    if (velocity) velocity_item(d, c, i);
}

}  // namespace cuda
}  // namespace drape
