#include "render/collider_meshes.h"

#include "drape/collider_motion.h"
#include "drape/collider_surface.h"

namespace drape {

void append_collider_surface(const Collider& c, std::vector<float>& verts, std::vector<unsigned>& indices) {
    const SurfaceMesh m = collider_surface(c);
    const unsigned first = static_cast<unsigned>(verts.size() / 6);
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const Vec3 p = m.positions[i], n = m.normals[i];
        verts.insert(verts.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    for (const Triangle& t : m.triangles)
        for (int k = 0; k < 3; ++k) indices.push_back(first + static_cast<unsigned>(t.v[k]));
}

Box collider_bounds(const Collider& c) {
    Box b;
    for (const Vec3& p : collider_surface(c).positions) b.add(p);
    return b;
}

Box collider_path_bounds(const Collider& c) {
    const ColliderMotion& m = c.motion;
    double span = 0.0;
    if (m.kind == MotionKind::Velocity) span = kFramedVelocitySeconds;
    if (m.kind == MotionKind::Keyframes && !m.keys.empty()) span = m.keys.back().time;
    if (!(span > 0.0)) return collider_bounds(c);
    Box b;
    for (int k = 0; k <= kFramedMotionSamples; ++k) {
        const Box at = collider_bounds(collider_at(c, span * k / kFramedMotionSamples));
        if (at.empty()) continue;
        b.add(at.lo);
        b.add(at.hi);
    }
    return b;
}

bool same_surface(const Collider& a, const Collider& b) {
    auto eq = [](Vec3 p, Vec3 q) { return p.x == q.x && p.y == q.y && p.z == q.z; };
    return a.type == b.type && eq(a.center, b.center) && eq(a.rotation_deg, b.rotation_deg) &&
           eq(a.half_extents, b.half_extents) && a.radius == b.radius && eq(a.a, b.a) && eq(a.b, b.b) &&
           a.mesh == b.mesh;
}

}  // namespace drape
