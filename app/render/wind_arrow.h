// The wind's arrow in the scene: where it stands, how long it is, and its triangles.
#pragma once

#include <vector>

#include "drape/math.h"

namespace drape {

/// Arrow length per m/s of wind, as a share of the cloth's size: a 6 m/s wind on a 1.5 m flag
/// draws 0.45 m, a gale (30 m/s) 1.5 cloths, the most it draws.
constexpr float kWindArrowPerSpeed = 0.05f;
/// The longest arrow, in cloth sizes.
constexpr float kWindArrowMax = 1.5f;

/// Where the arrow goes for wind `wind` (m/s) at a cloth of rest centre `center` and size
/// `size` (m): its tip half a cloth upwind of the centre, pointing downwind, as long as the wind
/// is fast. `len` 0: no arrow (still air).
struct WindArrow {
    Vec3 tail;         ///< start (m)
    Vec3 dir;          ///< unit, downwind
    float len = 0.0f;  ///< length (m)
};
/// The arrow for `wind` at a cloth of rest centre `center` and size `size`.
WindArrow wind_arrow(Vec3 wind, Vec3 center, float size);

/// Triangles of a shaft and a cone along the arrow, thick by `size` (the cloth's): 6 floats a
/// vertex (position, normal), 3 vertices a triangle, as set_position_normal_layout reads them.
std::vector<float> wind_arrow_mesh(const WindArrow& a, float size);

}  // namespace drape
