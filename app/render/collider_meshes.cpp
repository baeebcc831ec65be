#include "render/collider_meshes.h"

#include <cmath>

namespace drape {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kSlices = 40;  // around a sphere or capsule
constexpr int kStacks = 20;  // pole to pole (even: a capsule splits at the equator)

unsigned vertex_count(const std::vector<float>& verts) { return static_cast<unsigned>(verts.size() / 6); }

void push(std::vector<float>& verts, Vec3 p, Vec3 n) { verts.insert(verts.end(), {p.x, p.y, p.z, n.x, n.y, n.z}); }

Vec3 unit(Vec3 v) {
    const float l = length(v);
    return l > 0.0f ? v * (1.0f / l) : Vec3{0.0f, 1.0f, 0.0f};
}

// Two unit vectors perpendicular to `axis` and to each other (e1 x e2 = axis).
void basis(Vec3 axis, Vec3* e1, Vec3* e2) {
    const Vec3 helper = std::fabs(axis.y) < 0.9f ? Vec3{0.0f, 1.0f, 0.0f} : Vec3{1.0f, 0.0f, 0.0f};
    *e1 = unit(cross(helper, axis));
    *e2 = cross(axis, *e1);
}

// A sphere of `radius` around `axis`, its upper half (towards +axis) centred on `top` and its
// lower half on `bottom`: a sphere when they coincide, else a capsule (the equator doubled).
void round_surface(Vec3 top, Vec3 bottom, Vec3 axis, float radius, std::vector<float>& verts,
                   std::vector<unsigned>& idx) {
    Vec3 e1, e2;
    basis(axis, &e1, &e2);
    const unsigned first = vertex_count(verts), row = kSlices + 1;
    int rings = 0;
    for (int j = 0; j <= kStacks; ++j) {
        const float th = kPi * static_cast<float>(j) / kStacks;  // 0 at +axis
        for (int half = 0; half < 2; ++half) {
            if (half == 1 && j != kStacks / 2) continue;  // the equator once per half
            const Vec3 centre = (j < kStacks / 2 || (j == kStacks / 2 && half == 0)) ? top : bottom;
            for (int i = 0; i <= kSlices; ++i) {
                const float ph = 2.0f * kPi * static_cast<float>(i) / kSlices;
                const Vec3 n = axis * std::cos(th) + (e1 * std::cos(ph) + e2 * std::sin(ph)) * std::sin(th);
                push(verts, centre + n * radius, n);
            }
            ++rings;
        }
    }
    for (int j = 0; j + 1 < rings; ++j)
        for (int i = 0; i < kSlices; ++i) {
            const unsigned a = first + static_cast<unsigned>(j) * row + static_cast<unsigned>(i), b = a + row;
            idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
}

void box_surface(const Collider& c, const Vec3 ax[3], std::vector<float>& verts, std::vector<unsigned>& idx) {
    const float h[3] = {c.half_extents.x, c.half_extents.y, c.half_extents.z};
    for (int k = 0; k < 3; ++k)
        for (int sign = -1; sign <= 1; sign += 2) {
            // Face of axis k on side `sign`; u, v the other two axes, ordered so u x v points out.
            const int u = (k + 1) % 3, v = (k + 2) % 3;
            const Vec3 n = ax[k] * static_cast<float>(sign);
            const Vec3 centre = c.center + n * h[k];
            const Vec3 du = ax[u] * h[u], dv = ax[v] * (h[v] * static_cast<float>(sign));
            const unsigned first = vertex_count(verts);
            push(verts, centre - du - dv, n);
            push(verts, centre + du - dv, n);
            push(verts, centre + du + dv, n);
            push(verts, centre - du + dv, n);
            idx.insert(idx.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
        }
}

void mesh_surface(const Collider& c, const Vec3 ax[3], std::vector<float>& verts, std::vector<unsigned>& idx) {
    const ColliderMesh& m = *c.mesh;
    auto world = [&](Vec3 l) { return ax[0] * l.x + ax[1] * l.y + ax[2] * l.z; };
    for (const Triangle& t : m.triangles) {
        const Vec3 a = m.vertices[t.v[0]], b = m.vertices[t.v[1]], d = m.vertices[t.v[2]];
        const Vec3 n = unit(world(cross(b - a, d - a)));
        const unsigned first = vertex_count(verts);
        for (Vec3 p : {a, b, d}) push(verts, c.center + world(p), n);
        idx.insert(idx.end(), {first, first + 1, first + 2});
    }
}

}  // namespace

void append_collider_surface(const Collider& c, std::vector<float>& verts, std::vector<unsigned>& indices) {
    Vec3 ax[3];
    collider_axes(c, ax);
    switch (c.type) {
        case ColliderType::Sphere:
            round_surface(c.center, c.center, Vec3{0.0f, 1.0f, 0.0f}, c.radius, verts, indices);
            break;
        case ColliderType::Capsule: {
            const Vec3 d = c.b - c.a;
            round_surface(c.b, c.a, length(d) > 0.0f ? unit(d) : Vec3{0.0f, 1.0f, 0.0f}, c.radius, verts, indices);
            break;
        }
        case ColliderType::Box:
            box_surface(c, ax, verts, indices);
            break;
        case ColliderType::Mesh:
            if (c.mesh) mesh_surface(c, ax, verts, indices);
            break;
    }
}

Box collider_bounds(const Collider& c) {
    std::vector<float> verts;
    std::vector<unsigned> idx;
    append_collider_surface(c, verts, idx);
    Box b;
    for (size_t i = 0; i + 5 < verts.size(); i += 6) b.add(Vec3{verts[i], verts[i + 1], verts[i + 2]});
    return b;
}

bool same_surface(const Collider& a, const Collider& b) {
    auto eq = [](Vec3 p, Vec3 q) { return p.x == q.x && p.y == q.y && p.z == q.z; };
    return a.type == b.type && eq(a.center, b.center) && eq(a.rotation_deg, b.rotation_deg) &&
           eq(a.half_extents, b.half_extents) && a.radius == b.radius && eq(a.a, b.a) && eq(a.b, b.b) &&
           a.mesh == b.mesh;
}

}  // namespace drape
