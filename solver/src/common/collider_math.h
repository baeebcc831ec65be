// Per-particle collider formulas, written once for every backend (CUDA compiles them as
// __host__ __device__): signed distance and outward normal of each collider shape, and the
// contact response (friction blend toward the substep's start, then a push out along the
// normal). Colliders reach the backends as a flat array of ColliderItem built on the host.
#pragma once

#include <cstdint>
#include <vector>

#include "common/depenetration.h"
#include "drape/collision.h"
#include "drape/math.h"
#include "drape/tunables.h"

namespace drape {

/// Distance reported outside a mesh's SDF box: far enough that nothing touches.
constexpr float kColliderFar = 1e30f;

/// One collider as the per-particle code reads it (derived from Collider on the host, the
/// same bits on every backend).
struct ColliderItem {
    int32_t type = 0;      ///< ColliderType
    int32_t nx = 0;        ///< mesh: SDF nodes along x
    int32_t ny = 0;        ///< mesh: SDF nodes along y
    int32_t nz = 0;        ///< mesh: SDF nodes along z
    Vec3 center;           ///< sphere, box: centre; capsule: end a; mesh: translation; plane: y its height
    Vec3 u{1, 0, 0};       ///< box, mesh: local x axis in world space
    Vec3 v{0, 1, 0};       ///< box, mesh: local y axis in world space
    Vec3 w{0, 0, 1};       ///< box, mesh: local z axis in world space
    Vec3 half;             ///< box: half extents
    Vec3 ab;               ///< capsule: b - a
    float radius = 0.0f;   ///< sphere, capsule
    float inv_ab2 = 0.0f;  ///< capsule: 1 / |b - a|^2 (0 when a == b)
    Vec3 sdf_origin;       ///< mesh: node (0, 0, 0) in the mesh frame
    float sdf_inv_cell = 0.0f;  ///< mesh: 1 / node spacing
    int64_t sdf_offset = 0;     ///< mesh: first value in the concatenated SDF array
    float extra_reach = 0.0f;   ///< mesh: kSdfEdgeAllowance cells added to the reach
    /// Moving (common/collider_frames.h): the fields above are the pose at the substep's end,
    /// center0 and u0, v0, w0 (the point `center` and the axes) the pose at its start.
    int32_t moving = 0;
    Vec3 center0;          ///< moving: `center` at the substep's start
    Vec3 u0{1, 0, 0};      ///< moving: u at the substep's start
    Vec3 v0{0, 1, 0};      ///< moving: v at the substep's start
    Vec3 w0{0, 0, 1};      ///< moving: w at the substep's start
};

/// Everything the collider pass reads (host or device pointers).
struct ColliderView {
    const ColliderItem* items = nullptr;  ///< colliders
    int count = 0;                        ///< number of colliders
    const float* sdf = nullptr;           ///< all mesh SDF values, concatenated
    float reach = 0.0f;                   ///< contact distance from the surface (the thickness)
    float friction = 0.0f;                ///< blend toward the substep's start on contact
    /// Depth a particle already inside at the substep's start loses per substep at most
    /// (common/depenetration.h).
    float lift = 0.0f;
};

/// The flat items of a collider list and the SDF values they index (host side).
struct ColliderSet {
    std::vector<ColliderItem> items;  ///< one per collider, in list order
    std::vector<float> sdf;           ///< the meshes' SDF values, in list order
    /// Meshes in list order (a backend re-uploads `sdf` only when these change).
    std::vector<const ColliderMesh*> meshes;
};
/// Builds the items (rotations to axes in double precision, then rounded once).
ColliderSet make_collider_set(const std::vector<Collider>& colliders);
/// The item of one collider where its fields place it, its SDF (if any) at offset 0.
ColliderItem make_collider_item(const Collider& c);

DRAPE_HD float cmin(float a, float b) { return a < b ? a : b; }
DRAPE_HD float cmax(float a, float b) { return a > b ? a : b; }

/// World vector of local components along the item's axes.
DRAPE_HD Vec3 to_world(const ColliderItem& c, Vec3 l) { return c.u * l.x + c.v * l.y + c.w * l.z; }
/// Local components of a world offset.
DRAPE_HD Vec3 to_local(const ColliderItem& c, Vec3 d) { return Vec3{dot(d, c.u), dot(d, c.v), dot(d, c.w)}; }

/// Trilinear SDF value at local point q and its (unnormalised) gradient within the cell.
/// Outside the grid: kColliderFar and a zero gradient.
DRAPE_HD float sdf_sample(const ColliderItem& c, const float* values, Vec3 q, Vec3* grad) {
    *grad = Vec3{0.0f, 0.0f, 0.0f};
    const Vec3 g = (q - c.sdf_origin) * c.sdf_inv_cell;
    const float hx = static_cast<float>(c.nx - 1), hy = static_cast<float>(c.ny - 1), hz = static_cast<float>(c.nz - 1);
    if (!(g.x >= 0.0f && g.y >= 0.0f && g.z >= 0.0f && g.x <= hx && g.y <= hy && g.z <= hz)) return kColliderFar;
    int i = static_cast<int>(floorf(g.x)), j = static_cast<int>(floorf(g.y)), k = static_cast<int>(floorf(g.z));
    if (i > c.nx - 2) i = c.nx - 2;
    if (j > c.ny - 2) j = c.ny - 2;
    if (k > c.nz - 2) k = c.nz - 2;
    const float fx = g.x - static_cast<float>(i), fy = g.y - static_cast<float>(j), fz = g.z - static_cast<float>(k);
    const int64_t sx = 1, sy = c.nx, sz = static_cast<int64_t>(c.nx) * c.ny;
    const float* p = values + c.sdf_offset + i * sx + j * sy + k * sz;
    const float c000 = p[0], c100 = p[sx], c010 = p[sy], c110 = p[sy + sx];
    const float c001 = p[sz], c101 = p[sz + sx], c011 = p[sz + sy], c111 = p[sz + sy + sx];
    const float c00 = c000 + (c100 - c000) * fx, c10 = c010 + (c110 - c010) * fx;
    const float c01 = c001 + (c101 - c001) * fx, c11 = c011 + (c111 - c011) * fx;
    const float c0 = c00 + (c10 - c00) * fy, c1 = c01 + (c11 - c01) * fy;
    const float gx0 = (c100 - c000) + ((c110 - c010) - (c100 - c000)) * fy;
    const float gx1 = (c101 - c001) + ((c111 - c011) - (c101 - c001)) * fy;
    const float gy = (c10 - c00) + ((c11 - c01) - (c10 - c00)) * fz;
    *grad = Vec3{gx0 + (gx1 - gx0) * fz, gy, c1 - c0};
    return c0 + (c1 - c0) * fz;
}

/// Unit vector along `d`, or zero when it has no direction.
DRAPE_HD Vec3 unit_or_zero(Vec3 d) {
    const float len = length(d);
    return len > kMinConstraintLength ? d * (1.0f / len) : Vec3{0.0f, 0.0f, 0.0f};
}

/// Box: signed distance of local point l and the outward local normal.
DRAPE_HD float box_distance(Vec3 half, Vec3 l, Vec3* n) {
    const float ax = l.x < 0.0f ? -l.x : l.x, ay = l.y < 0.0f ? -l.y : l.y, az = l.z < 0.0f ? -l.z : l.z;
    const Vec3 q{ax - half.x, ay - half.y, az - half.z};
    const Vec3 sgn{l.x < 0.0f ? -1.0f : 1.0f, l.y < 0.0f ? -1.0f : 1.0f, l.z < 0.0f ? -1.0f : 1.0f};
    const Vec3 o{cmax(q.x, 0.0f), cmax(q.y, 0.0f), cmax(q.z, 0.0f)};
    const float olen = length(o);
    if (olen > 0.0f) {
        *n = Vec3{sgn.x * o.x, sgn.y * o.y, sgn.z * o.z} * (1.0f / olen);
        return olen;
    }
    // Inside: out through the nearest face (x, then y, then z on ties).
    if (q.x >= q.y && q.x >= q.z) { *n = Vec3{sgn.x, 0.0f, 0.0f}; return q.x; }
    if (q.y >= q.z) { *n = Vec3{0.0f, sgn.y, 0.0f}; return q.y; }
    *n = Vec3{0.0f, 0.0f, sgn.z};
    return q.z;
}

/// Signed distance of world point x to collider c (negative inside) and the outward unit
/// normal there (zero where it has no direction, e.g. at a sphere's centre).
DRAPE_HD float collider_eval(const ColliderItem& c, const float* sdf, Vec3 x, Vec3* n) {
    const Vec3 d = x - c.center;
    switch (c.type) {
        case static_cast<int32_t>(ColliderType::Sphere): {
            *n = unit_or_zero(d);
            return length(d) - c.radius;
        }
        case static_cast<int32_t>(ColliderType::Box): {
            Vec3 nl;
            const float phi = box_distance(c.half, to_local(c, d), &nl);
            *n = to_world(c, nl);
            return phi;
        }
        case static_cast<int32_t>(ColliderType::Capsule): {
            const float t = cmin(cmax(dot(d, c.ab) * c.inv_ab2, 0.0f), 1.0f);
            const Vec3 r = d - c.ab * t;
            *n = unit_or_zero(r);
            return length(r) - c.radius;
        }
        case static_cast<int32_t>(ColliderType::Plane): {
            *n = Vec3{0.0f, 1.0f, 0.0f};
            return d.y;
        }
        default: {  // mesh
            Vec3 g;
            const float phi = sdf_sample(c, sdf, to_local(c, d), &g);
            *n = unit_or_zero(to_world(c, g));
            return phi;
        }
    }
}

/// Where the surface point at `p` at the substep's start has gone by its end: `p` itself for
/// a still collider, else carried rigidly from the start pose to the end pose.
DRAPE_HD Vec3 carried_point(const ColliderItem& c, Vec3 p) {
    if (c.moving == 0) return p;
    const Vec3 d = p - c.center0;
    return c.center + to_world(c, Vec3{dot(d, c.u0), dot(d, c.v0), dot(d, c.w0)});
}

/// An attached particle's position: its point `local` of the collider's frame at the item's
/// (end) pose.
DRAPE_HD Vec3 attached_position(const ColliderItem& c, Vec3 local) { return c.center + to_world(c, local); }

/// Resolves particle x against every collider in list order: on contact (closer than the
/// reach, plus a mesh's edge allowance) it blends toward `prev` by the friction (`prev`
/// carried with a moving collider's surface, carried_point: friction acts on the motion
/// relative to the surface, and depth at the start is measured there), then moves
/// out along the normal to the reach, or, when `prev` was already deeper inside than one
/// lift, to `prev`'s depth less one lift (allowed_depth) and by one lift at most; along
/// `prev`'s normal when the nearest face turned by more than kMinFaceAgreement allows (back
/// through the face it came in by). Pinned particles (w = 0) neither move nor collide.
DRAPE_HD void collide_particle(const ColliderView& view, float w, Vec3 prev, Vec3& x) {
    if (w == 0.0f) return;
    for (int k = 0; k < view.count; ++k) {
        const ColliderItem& c = view.items[k];
        const float reach = view.reach + c.extra_reach;
        Vec3 n;
        float phi = collider_eval(c, view.sdf, x, &n);
        if (!(phi < reach)) continue;
        const Vec3 anchor = carried_point(c, prev);
        x = x * (1.0f - view.friction) + anchor * view.friction;
        phi = collider_eval(c, view.sdf, x, &n);
        if (!(phi < reach)) continue;
        Vec3 n0;
        const float phi0 = collider_eval(c, view.sdf, anchor, &n0);
        const float held = allowed_depth(reach - phi0, view.lift);
        const float target = reach - held;
        if (dot(n, n0) < kMinFaceAgreement && dot(n0, n0) > 0.0f) {  // (n0 = 0: no start face)
            n = n0;  // back through the face it came in by, onto the start's tangent plane
            phi = phi0 + dot(n0, x - anchor);
        }
        if (!(phi < target)) continue;
        // A penetration that was there at the substep's start yields to the cloth: pushed out
        // by one lift at most, so the solve can hold it where the cloth cannot follow.
        const float push = held > 0.0f && target - phi > view.lift ? view.lift : target - phi;
        x += n * push;
    }
}

}  // namespace drape
