// Ray picking for mouse dragging.
#pragma once

#include <vector>

#include "drape/model.h"

namespace drape {

/// A ray origin + t * dir (dir need not be normalised).
struct Ray {
    Vec3 origin;  ///< start
    Vec3 dir;     ///< direction
};

/// Result of a pick.
struct PickHit {
    int particle = -1;  ///< vertex of the hit triangle nearest the hit point; -1 = no hit
    int triangle = -1;  ///< nearest triangle hit
    float t = 0.0f;     ///< ray parameter of the hit (depth along the ray)
};

/// Nearest triangle hit by the ray over positions `x` (Moller-Trumbore, both faces).
PickHit pick(const std::vector<Triangle>& triangles, const std::vector<Vec3>& x, const Ray& ray);

/// Point on the ray at parameter t.
inline Vec3 ray_point(const Ray& r, float t) { return r.origin + r.dir * t; }

}  // namespace drape
