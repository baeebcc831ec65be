#include "render/wind_arrow.h"

#include <algorithm>
#include <cmath>

namespace drape {

namespace {

constexpr int kSides = 12;

Vec3 unit(Vec3 v) { return v * (1.0f / length(v)); }

void put(std::vector<float>& out, Vec3 p, Vec3 n) {
    out.insert(out.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
}

}  // namespace

WindArrow wind_arrow(Vec3 wind, Vec3 center, float size) {
    WindArrow a;
    const float speed = length(wind);
    if (!(speed > 1e-3f) || !(size > 0.0f)) return a;
    a.dir = wind * (1.0f / speed);
    a.len = std::min(speed * kWindArrowPerSpeed, kWindArrowMax) * size;
    const Vec3 tip = center - a.dir * (0.6f * size);
    a.tail = tip - a.dir * a.len;
    return a;
}

std::vector<float> wind_arrow_mesh(const WindArrow& a, float size) {
    std::vector<float> out;
    if (!(a.len > 0.0f)) return out;
    // Two axes across the arrow.
    const Vec3 helper = std::fabs(a.dir.y) < 0.9f ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    const Vec3 u = unit(cross(a.dir, helper)), w = cross(a.dir, u);
    const float r = std::max(0.01f, 0.015f * size);  // shaft radius
    const float head = std::min(0.35f * a.len, 5.0f * r), head_r = 2.2f * r;
    const Vec3 neck = a.tail + a.dir * (a.len - head), tip = a.tail + a.dir * a.len;
    for (int k = 0; k < kSides; ++k) {
        const float t0 = 6.2831853f * k / kSides, t1 = 6.2831853f * (k + 1) / kSides;
        const Vec3 r0 = u * std::cos(t0) + w * std::sin(t0), r1 = u * std::cos(t1) + w * std::sin(t1);
        // Shaft: two triangles of the side, from the tail to the neck.
        put(out, a.tail + r0 * r, r0);
        put(out, neck + r0 * r, r0);
        put(out, neck + r1 * r, r1);
        put(out, a.tail + r0 * r, r0);
        put(out, neck + r1 * r, r1);
        put(out, a.tail + r1 * r, r1);
        // Head: the cone's side, its normal tilted forward by its slope, and its base.
        const float slope = head_r / head;
        put(out, neck + r0 * head_r, unit(r0 + a.dir * slope));
        put(out, tip, unit(r0 + r1 + a.dir * (2.0f * slope)));
        put(out, neck + r1 * head_r, unit(r1 + a.dir * slope));
        put(out, neck, a.dir * -1.0f);
        put(out, neck + r1 * head_r, a.dir * -1.0f);
        put(out, neck + r0 * head_r, a.dir * -1.0f);
    }
    return out;
}

}  // namespace drape
