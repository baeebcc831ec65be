// Vertex normals computed on the host, for state that arrives from outside a step (load,
// set_state). Face normals are added per vertex in triangle order: the order every backend's
// per-vertex gather uses, so the bits match what a step would compute.
#pragma once

#include <vector>

#include "common/constraint_math.h"
#include "drape/model.h"

namespace drape {

/// Normals of `x` over `triangles` into `out` (resized to x.size()).
inline void host_vertex_normals(const std::vector<Triangle>& triangles, const std::vector<Vec3>& x,
                                std::vector<Vec3>& out) {
    out.assign(x.size(), Vec3{});
    for (const Triangle& t : triangles) {
        const Vec3 fn = face_normal(x[t.v[0]], x[t.v[1]], x[t.v[2]]);
        for (int j = 0; j < 3; ++j) out[t.v[j]] += fn;
    }
    for (Vec3& n : out) n = finish_normal(n);
}

}  // namespace drape
