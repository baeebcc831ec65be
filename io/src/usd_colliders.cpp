// The solids of a USD stage: the sphere and the ground, and each collider as a prim of its own
// kind (Sphere, Cube, Capsule, Mesh) placed by xform ops, so a DCC tool imports primitives.
#include <algorithm>
#include <cmath>

#include "drape/collider_surface.h"
#include "export_usd.h"
#include "float_text.h"

namespace drape {

namespace {

// The renderer's colours (app/render/renderer.h): the sphere and ground grey, the colliders' wood.
constexpr const char* kGreyColor = "(0.6, 0.6, 0.62)";
constexpr const char* kWoodColor = "(0.7, 0.58, 0.44)";

std::string num(float f) {
    std::string s;
    append_float(s, f);
    return s;
}

std::string vec(Vec3 v) {
    std::string s = "(";
    append_vec3(s, v, ", ");
    return s + ")";
}

std::string extent(Vec3 lo, Vec3 hi) { return "        float3[] extent = [" + vec(lo) + ", " + vec(hi) + "]\n"; }

// One prim, opened and closed here: `def TYPE "NAME"` under /World, its colour after any `extra`
// lines, then its body (lines at 8 spaces).
std::string prim(const char* type, const std::string& name, const char* color, const std::string& body,
                 const char* extra = "") {
    return "\n    def " + std::string(type) + " \"" + name + "\"\n    {\n" + extra +
           "        color3f[] primvars:displayColor = [" + color + "]\n" + body + "    }\n";
}

// Indents a prim's lines by 4 spaces (blank lines stay blank), to put it one level deeper.
std::string indented(const std::string& text) {
    std::string out;
    size_t at = 0;
    while (at < text.size()) {
        const size_t end = text.find('\n', at);
        if (end != at) out += "    ";
        out += text.substr(at, end - at + 1);
        at = end + 1;
    }
    return out;
}

// A unit quaternion (w, x, y, z) turning +y onto `d` (unit): the capsule's axis.
std::string orient_y_to(Vec3 d) {
    float w = 1.0f + d.y, x = d.z, y = 0.0f, z = -d.x;  // (1 + y.d, y x d), normalised below
    if (w < 1e-6f) w = 0.0f, x = 1.0f, z = 0.0f;       // d = -y: half a turn about x
    const float n = std::sqrt(w * w + x * x + y * y + z * z);
    return "(" + num(w / n) + ", " + num(x / n) + ", " + num(y / n) + ", " + num(z / n) + ")";
}

std::string translate_rotate(Vec3 center, Vec3 rotation_deg, const char* scale) {
    std::string s = "        double3 xformOp:translate = " + vec(center) + "\n";
    s += "        float3 xformOp:rotateXYZ = " + vec(rotation_deg) + "\n";
    if (scale) s += std::string("        float3 xformOp:scale = ") + scale + "\n";
    s += std::string("        uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:rotateXYZ\"") +
         (scale ? ", \"xformOp:scale\"]\n" : "]\n");
    return s;
}

std::string mesh_body(const std::vector<Vec3>& points, const std::vector<Triangle>& tris) {
    Vec3 lo = points.empty() ? Vec3{} : points[0], hi = lo;
    for (const Vec3& p : points) {
        lo = Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    std::string s = extent(lo, hi) + "        int[] faceVertexCounts = [";
    for (size_t i = 0; i < tris.size(); ++i) s += i ? ", 3" : "3";
    s += "]\n        int[] faceVertexIndices = [";
    for (size_t i = 0; i < tris.size(); ++i)
        for (int k = 0; k < 3; ++k) s += (i || k ? ", " : "") + std::to_string(tris[i].v[k]);
    s += "]\n        point3f[] points = [";
    for (size_t i = 0; i < points.size(); ++i) s += (i ? ", " : "") + vec(points[i]);
    return s + "]\n        uniform token subdivisionScheme = \"none\"\n";
}

// One collider as its prim's body (without the opening lines); "" for a mesh not read.
std::string collider_body(const Collider& c) {
    switch (c.type) {
        case ColliderType::Sphere: {
            const Vec3 r{c.radius, c.radius, c.radius};
            return "        double radius = " + num(c.radius) + "\n" + extent(r * -1.0f, r) +
                   "        double3 xformOp:translate = " + vec(c.center) +
                   "\n        uniform token[] xformOpOrder = [\"xformOp:translate\"]\n";
        }
        case ColliderType::Box:  // a cube of side 2 scaled by the half sizes
            return "        double size = 2\n" + extent(Vec3{-1, -1, -1}, Vec3{1, 1, 1}) +
                   translate_rotate(c.center, c.rotation_deg, vec(c.half_extents).c_str());
        case ColliderType::Capsule: {
            const Vec3 d = c.b - c.a;
            const float h = length(d), r = c.radius;
            return "        uniform token axis = \"Y\"\n        double height = " + num(h) + "\n        double radius = " +
                   num(r) + "\n" + extent(Vec3{-r, -0.5f * h - r, -r}, Vec3{r, 0.5f * h + r, r}) +
                   "        double3 xformOp:translate = " + vec((c.a + c.b) * 0.5f) + "\n        quatf xformOp:orient = " +
                   orient_y_to(h > 0.0f ? d * (1.0f / h) : Vec3{0, 1, 0}) +
                   "\n        uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:orient\"]\n";
        }
        case ColliderType::Mesh:
            if (!c.mesh) return "";
            return mesh_body(c.mesh->vertices, c.mesh->triangles) + translate_rotate(c.center, c.rotation_deg, nullptr);
        case ColliderType::Plane: {  // its drawn square (collider_surface), a mesh in place
            const SurfaceMesh s = collider_surface(c);
            return mesh_body(s.positions, s.triangles);
        }
    }
    return "";
}

const char* prim_type(ColliderType t) {
    switch (t) {
        case ColliderType::Sphere: return "Sphere";
        case ColliderType::Box: return "Cube";
        case ColliderType::Capsule: return "Capsule";
        case ColliderType::Mesh:
        case ColliderType::Plane: break;
    }
    return "Mesh";
}

}  // namespace

std::string usd_solids(const ClothModel& model, const SimParams& p) {
    std::string out;
    if (p.sphere)
        out += prim("Sphere", "Sphere", kGreyColor, collider_body(sphere_collider(p.sphere_center, p.sphere_radius)));
    if (p.ground) {
        const float g = ground_half_size(model);
        std::vector<Vec3> corners = {Vec3{-g, 0, -g}, Vec3{-g, 0, g}, Vec3{g, 0, g}, Vec3{g, 0, -g}};
        const std::string body = mesh_body(corners, {Triangle{{0, 1, 2}}, Triangle{{0, 2, 3}}});
        out += prim("Mesh", "Ground", kGreyColor, body, "        uniform bool doubleSided = 1\n");
    }
    std::string colliders;
    for (size_t k = 0; k < p.colliders.size(); ++k) {
        const std::string body = collider_body(p.colliders[k]);
        if (body.empty()) continue;
        colliders += indented(prim(prim_type(p.colliders[k].type), collider_name(p.colliders[k], k), kWoodColor, body));
    }
    if (!colliders.empty()) out += "\n    def Xform \"Colliders\"\n    {" + colliders + "    }\n";
    return out;
}

}  // namespace drape
