#include "drape/pick.h"

#include <cmath>

#include "drape/tunables.h"

namespace drape {

PickHit pick(const std::vector<Triangle>& triangles, const std::vector<Vec3>& x, const Ray& ray) {
    PickHit best;
    const float len = length(ray.dir);
    if (!(len > 0.0f)) return best;
    for (size_t k = 0; k < triangles.size(); ++k) {
        const Triangle& t = triangles[k];
        const Vec3 a = x[t.v[0]], b = x[t.v[1]], c = x[t.v[2]];
        // Moller-Trumbore, accepting both faces (cloth is two-sided).
        const Vec3 e1 = b - a, e2 = c - a;
        const Vec3 pv = cross(ray.dir, e2);
        const float det = dot(e1, pv);
        if (std::fabs(det) < 1e-12f) continue;
        const float inv = 1.0f / det;
        const Vec3 tv = ray.origin - a;
        const float u = dot(tv, pv) * inv;
        if (u < 0.0f || u > 1.0f) continue;
        const Vec3 qv = cross(tv, e1);
        const float v = dot(ray.dir, qv) * inv;
        if (v < 0.0f || u + v > 1.0f) continue;
        const float tt = dot(e2, qv) * inv;
        if (tt * len < kPickMinDistance) continue;
        if (best.triangle < 0 || tt < best.t) {
            best.triangle = static_cast<int>(k);
            best.t = tt;
        }
    }
    if (best.triangle < 0) return best;
    const Vec3 hit = ray_point(ray, best.t);
    const Triangle& t = triangles[best.triangle];
    float dmin = INFINITY;
    for (int j = 0; j < 3; ++j) {
        float d = length(x[t.v[j]] - hit);
        if (d < dmin) { dmin = d; best.particle = t.v[j]; }
    }
    return best;
}

}  // namespace drape
