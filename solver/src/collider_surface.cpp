#include "drape/collider_surface.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace drape {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kSlices = 40;  // around a sphere or capsule
constexpr int kStacks = 20;  // pole to pole (even: a capsule splits at the equator)

int vertex_count(const SurfaceMesh& m) { return static_cast<int>(m.positions.size()); }

void push(SurfaceMesh& m, Vec3 p, Vec3 n) {
    m.positions.push_back(p);
    m.normals.push_back(n);
}

void tri(SurfaceMesh& m, int a, int b, int c) { m.triangles.push_back(Triangle{{a, b, c}}); }

// The square of half side g at height y around the y axis, facing up.
void plane_surface(float y, float g, SurfaceMesh& m) {
    const Vec3 up{0.0f, 1.0f, 0.0f};
    for (Vec3 p : {Vec3{-g, y, -g}, Vec3{-g, y, g}, Vec3{g, y, g}, Vec3{g, y, -g}}) push(m, p, up);
    tri(m, 0, 1, 2);  // counter-clockwise seen from above
    tri(m, 0, 2, 3);
}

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
void round_surface(Vec3 top, Vec3 bottom, Vec3 axis, float radius, SurfaceMesh& m) {
    Vec3 e1, e2;
    basis(axis, &e1, &e2);
    const int first = vertex_count(m), row = kSlices + 1;
    int rings = 0;
    for (int j = 0; j <= kStacks; ++j) {
        const float th = kPi * static_cast<float>(j) / kStacks;  // 0 at +axis
        for (int half = 0; half < 2; ++half) {
            if (half == 1 && j != kStacks / 2) continue;  // the equator once per half
            const Vec3 centre = (j < kStacks / 2 || (j == kStacks / 2 && half == 0)) ? top : bottom;
            for (int i = 0; i <= kSlices; ++i) {
                const float ph = 2.0f * kPi * static_cast<float>(i) / kSlices;
                const Vec3 n = axis * std::cos(th) + (e1 * std::cos(ph) + e2 * std::sin(ph)) * std::sin(th);
                push(m, centre + n * radius, n);
            }
            ++rings;
        }
    }
    for (int j = 0; j + 1 < rings; ++j)
        for (int i = 0; i < kSlices; ++i) {
            const int a = first + j * row + i, b = a + row;
            tri(m, a, b, a + 1);
            tri(m, a + 1, b, b + 1);
        }
}

void box_surface(const Collider& c, const Vec3 ax[3], SurfaceMesh& m) {
    const float h[3] = {c.half_extents.x, c.half_extents.y, c.half_extents.z};
    for (int k = 0; k < 3; ++k)
        for (int sign = -1; sign <= 1; sign += 2) {
            // Face of axis k on side `sign`; u, v the other two axes, ordered so u x v points out.
            const int u = (k + 1) % 3, v = (k + 2) % 3;
            const Vec3 n = ax[k] * static_cast<float>(sign);
            const Vec3 centre = c.center + n * h[k];
            const Vec3 du = ax[u] * h[u], dv = ax[v] * (h[v] * static_cast<float>(sign));
            const int first = vertex_count(m);
            push(m, centre - du - dv, n);
            push(m, centre + du - dv, n);
            push(m, centre + du + dv, n);
            push(m, centre - du + dv, n);
            tri(m, first, first + 1, first + 2);
            tri(m, first, first + 2, first + 3);
        }
}

void mesh_surface(const Collider& c, const Vec3 ax[3], SurfaceMesh& m) {
    const ColliderMesh& cm = *c.mesh;
    auto world = [&](Vec3 l) { return ax[0] * l.x + ax[1] * l.y + ax[2] * l.z; };
    for (const Triangle& t : cm.triangles) {
        const Vec3 a = cm.vertices[t.v[0]], b = cm.vertices[t.v[1]], d = cm.vertices[t.v[2]];
        const Vec3 n = unit(world(cross(b - a, d - a)));
        const int first = vertex_count(m);
        for (Vec3 p : {a, b, d}) push(m, c.center + world(p), n);
        tri(m, first, first + 1, first + 2);
    }
}

}  // namespace

SurfaceMesh collider_surface(const Collider& c) {
    SurfaceMesh m;
    Vec3 ax[3];
    collider_axes(c, ax);
    switch (c.type) {
        case ColliderType::Sphere:
            round_surface(c.center, c.center, Vec3{0.0f, 1.0f, 0.0f}, c.radius, m);
            break;
        case ColliderType::Capsule: {
            const Vec3 d = c.b - c.a;
            round_surface(c.b, c.a, length(d) > 0.0f ? unit(d) : Vec3{0.0f, 1.0f, 0.0f}, c.radius, m);
            break;
        }
        case ColliderType::Box:
            box_surface(c, ax, m);
            break;
        case ColliderType::Mesh:
            if (c.mesh) mesh_surface(c, ax, m);
            break;
        case ColliderType::Plane:  // unbounded: the square the ground of a 5 m scene is written as
            plane_surface(c.center.y, kPlaneSurfaceHalfSize, m);
            break;
    }
    return m;
}

std::string collider_name(const Collider& c, size_t index) {
    std::string name = to_string(c.type);
    if (!name.empty()) name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    return name + "_" + std::to_string(index + 1);
}

float ground_half_size(const ClothModel& model) {
    float reach = kPlaneSurfaceHalfSize;
    for (const Vec3& v : model.positions) reach = std::max(reach, 2.0f * std::max(std::fabs(v.x), std::fabs(v.z)));
    return reach;
}

std::vector<SurfaceMesh> scene_surfaces(const ClothModel& model, const SimParams& params) {
    std::vector<SurfaceMesh> out;
    if (params.sphere) {
        out.push_back(collider_surface(sphere_collider(params.sphere_center, params.sphere_radius)));
        out.back().name = "Sphere";
    }
    if (params.ground) {
        SurfaceMesh ground;
        ground.name = "Ground";
        plane_surface(0.0f, ground_half_size(model), ground);
        out.push_back(ground);
    }
    for (size_t k = 0; k < params.colliders.size(); ++k) {
        out.push_back(collider_surface(params.colliders[k]));
        out.back().name = collider_name(params.colliders[k], k);
    }
    return out;
}

}  // namespace drape
