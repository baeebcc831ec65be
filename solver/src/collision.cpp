// Colliders: constructors, validation, the flat items the backends read, and the
// self-collision radius and interpenetration measures.
#include "drape/collision.h"

#include "drape/collider_motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "common/collider_math.h"
#include "common/self_collision_math.h"
#include "drape/tunables.h"

namespace drape {

const char* to_string(ColliderType t) {
    switch (t) {
        case ColliderType::Sphere: return "sphere";
        case ColliderType::Box: return "box";
        case ColliderType::Capsule: return "capsule";
        case ColliderType::Mesh: return "mesh";
        case ColliderType::Plane: return "plane";
    }
    return "unknown";
}

Result<ColliderType> parse_collider_type(const std::string& name) {
    std::vector<std::string> names;
    for (ColliderType t : {ColliderType::Sphere, ColliderType::Box, ColliderType::Capsule, ColliderType::Mesh,
                           ColliderType::Plane}) {
        if (name == to_string(t)) return t;
        names.push_back(to_string(t));
    }
    return Result<ColliderType>::failure("unknown collider type '" + name + "' (choose " + choice_list(names) + ")");
}

const char* to_string(ColliderResolve r) {
    return r == ColliderResolve::BeforeSolve ? "before_solve" : "after_solve";
}

Result<ColliderResolve> parse_collider_resolve(const std::string& name) {
    for (ColliderResolve r : {ColliderResolve::AfterSolve, ColliderResolve::BeforeSolve})
        if (name == to_string(r)) return r;
    return Result<ColliderResolve>::failure("unknown resolve '" + name + "' (choose after_solve or before_solve)");
}

Collider plane_collider(float height, ColliderResolve resolve) {
    Collider c;
    c.type = ColliderType::Plane;
    c.center = Vec3{0.0f, height, 0.0f};
    c.resolve = resolve;
    return c;
}

Collider sphere_collider(Vec3 center, float radius) {
    Collider c;
    c.type = ColliderType::Sphere;
    c.center = center;
    c.radius = radius;
    return c;
}

Collider box_collider(Vec3 center, Vec3 half_extents, Vec3 rotation_deg) {
    Collider c;
    c.type = ColliderType::Box;
    c.center = center;
    c.half_extents = half_extents;
    c.rotation_deg = rotation_deg;
    return c;
}

Collider capsule_collider(Vec3 a, Vec3 b, float radius) {
    Collider c;
    c.type = ColliderType::Capsule;
    c.a = a;
    c.b = b;
    c.radius = radius;
    return c;
}

Collider mesh_collider(std::shared_ptr<const ColliderMesh> mesh, Vec3 translation, Vec3 rotation_deg) {
    Collider c;
    c.type = ColliderType::Mesh;
    c.mesh = std::move(mesh);
    c.center = translation;
    c.rotation_deg = rotation_deg;
    return c;
}

namespace {

bool fin(float v) { return std::isfinite(v); }
bool fin3(Vec3 v) { return fin(v.x) && fin(v.y) && fin(v.z); }

// Columns of R = Rz Ry Rx (degrees), in double, rounded once.
void rotation_axes(Vec3 deg, Vec3* u, Vec3* v, Vec3* w) {
    const double k = 3.14159265358979323846 / 180.0;
    const double cx = std::cos(deg.x * k), sx = std::sin(deg.x * k);
    const double cy = std::cos(deg.y * k), sy = std::sin(deg.y * k);
    const double cz = std::cos(deg.z * k), sz = std::sin(deg.z * k);
    const double r[3][3] = {
        {cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx},
        {sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx},
        {-sy, cy * sx, cy * cx},
    };
    auto col = [&](int j) {
        return Vec3{static_cast<float>(r[0][j]), static_cast<float>(r[1][j]), static_cast<float>(r[2][j])};
    };
    *u = col(0);
    *v = col(1);
    *w = col(2);
}

}  // namespace

namespace {

// Within the scene's bounds (tunables.h kMaxSceneExtent, as the sphere and the thickness).
bool in_scene(float v) { return fin(v) && std::fabs(v) <= kMaxSceneExtent; }
bool in_scene3(Vec3 v) { return in_scene(v.x) && in_scene(v.y) && in_scene(v.z); }
bool size_ok(float v) { return in_scene(v) && v > 0.0f; }
const std::string kWithin = "within +-" + std::to_string(static_cast<int>(kMaxSceneExtent)) + " m";
const std::string kAtMost = "(at most " + std::to_string(static_cast<int>(kMaxSceneExtent)) + " m)";

}  // namespace

namespace {

std::string validate_shape(const Collider& c) {
    switch (c.type) {
        case ColliderType::Sphere:
            if (!in_scene3(c.center)) return "the sphere centre must be finite and " + kWithin;
            if (!size_ok(c.radius)) return "the sphere radius must be finite and > 0 " + kAtMost;
            return "";
        case ColliderType::Box:
            if (!in_scene3(c.center) || !fin3(c.rotation_deg))
                return "the box centre must be finite and " + kWithin + ", its rotation finite";
            if (!size_ok(c.half_extents.x) || !size_ok(c.half_extents.y) || !size_ok(c.half_extents.z))
                return "the box half extents must be finite and > 0 " + kAtMost;
            return "";
        case ColliderType::Capsule:
            if (!in_scene3(c.a) || !in_scene3(c.b)) return "the capsule ends must be finite and " + kWithin;
            if (!size_ok(c.radius)) return "the capsule radius must be finite and > 0 " + kAtMost;
            return "";
        case ColliderType::Mesh:
            if (!c.mesh)
                return c.mesh_file.empty() ? "a mesh collider needs a mesh"
                                           : "the mesh collider " + c.mesh_file + " has not been read (load_colliders)";
            if (!in_scene3(c.center) || !fin3(c.rotation_deg))
                return "the mesh placement must be finite and " + kWithin;
            if (!in_scene3(c.mesh->min) || !in_scene3(c.mesh->max))
                return "the mesh (scaled) must lie " + kWithin + " of its origin";
            if (c.mesh->sdf.nx < 2 || c.mesh->sdf.ny < 2 || c.mesh->sdf.nz < 2 ||
                c.mesh->sdf.values.size() !=
                    static_cast<size_t>(c.mesh->sdf.nx) * c.mesh->sdf.ny * static_cast<size_t>(c.mesh->sdf.nz))
                return "the mesh has no signed distance field";
            return "";
        case ColliderType::Plane:
            if (!in_scene(c.center.y)) return "the plane's height must be finite and " + kWithin;
            return "";
    }
    return "unknown collider type";
}

// A collider resolved before the solve has the seed's response, written for a still sphere
// or plane (constraint_math.h integrate_particle).
std::string validate_resolve(const Collider& c) {
    if (c.resolve == ColliderResolve::AfterSolve) return "";
    if (c.resolve != ColliderResolve::BeforeSolve) return "unknown collider resolve";
    if (c.type != ColliderType::Sphere && c.type != ColliderType::Plane)
        return std::string("a ") + to_string(c.type) + " cannot be resolved before the solve (only a sphere or a plane)";
    if (c.motion.kind != MotionKind::None) return "a collider resolved before the solve cannot move";
    if (c.attach.region != ColliderAttach::Region::None)
        return "a collider resolved before the solve cannot hold particles (attach)";
    return "";
}

}  // namespace

std::string validate_collider(const Collider& c) {
    std::string e = validate_shape(c);
    if (e.empty()) e = validate_resolve(c);
    return e.empty() ? validate_motion(c) : e;
}

void collider_axes(const Collider& c, Vec3 axes[3]) { rotation_axes(c.rotation_deg, &axes[0], &axes[1], &axes[2]); }

ColliderItem make_collider_item(const Collider& c) {
    ColliderItem it;
    it.type = static_cast<int32_t>(c.type);
    it.center = c.type == ColliderType::Capsule ? c.a : c.center;
    rotation_axes(c.rotation_deg, &it.u, &it.v, &it.w);
    it.half = c.half_extents;
    it.radius = c.radius;
    it.ab = c.b - c.a;
    const float ab2 = dot(it.ab, it.ab);
    it.inv_ab2 = ab2 > 0.0f ? 1.0f / ab2 : 0.0f;
    if (c.type == ColliderType::Mesh && c.mesh) {
        const SdfGrid& g = c.mesh->sdf;
        it.nx = g.nx;
        it.ny = g.ny;
        it.nz = g.nz;
        it.sdf_origin = g.origin;
        it.sdf_inv_cell = 1.0f / g.cell;
        it.extra_reach = kSdfEdgeAllowance * g.cell;
    }
    return it;
}

ColliderSet make_collider_set(const std::vector<Collider>& colliders) {
    ColliderSet set;
    for (const Collider& c : colliders) {
        ColliderItem it = make_collider_item(c);
        const bool mesh = c.type == ColliderType::Mesh && c.mesh;
        if (mesh) {
            it.sdf_offset = static_cast<int64_t>(set.sdf.size());
            set.sdf.insert(set.sdf.end(), c.mesh->sdf.values.begin(), c.mesh->sdf.values.end());
        }
        set.meshes.push_back(mesh ? c.mesh.get() : nullptr);
        set.items.push_back(it);
    }
    return set;
}

float collider_distance(const Collider& c, Vec3 p) {
    // The mesh's own SDF values (no copy): this is called per particle by checks and reports.
    const ColliderItem it = make_collider_item(c);
    const float* sdf = c.type == ColliderType::Mesh && c.mesh ? c.mesh->sdf.values.data() : nullptr;
    Vec3 n;
    return collider_eval(it, sdf, p, &n);
}

float effective_collision_radius(const ClothModel& model, float radius) {
    if (radius > 0.0f) return radius;
    double sum = 0.0;
    long long count = 0;
    for (int pass = 0; pass < 2 && count == 0; ++pass) {
        for (const DistanceConstraint& c : model.constraints) {
            if (pass == 0 && c.type != ConstraintType::Stretch) continue;
            sum += c.rest;
            ++count;
        }
    }
    const double mean = count > 0 ? sum / static_cast<double>(count) : 0.0;
    return mean > 0.0 ? static_cast<float>(0.5 * mean) : 0.005f;
}

float cloth_extent(const ClothModel& model) {
    if (model.positions.empty()) return 0.0f;
    Vec3 lo = model.positions[0], hi = lo;
    for (const Vec3& p : model.positions) {
        lo = Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return std::max(hi.x - lo.x, std::max(hi.y - lo.y, hi.z - lo.z));
}

std::string validate_collision_radius(const ClothModel& model, float radius) {
    if (!fin(radius) || !(radius > 0.0f)) return "the collision radius must be a finite number > 0 (m)";
    const float extent = cloth_extent(model);
    if (radius > extent) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "the collision radius %g m is larger than the cloth (%g m across)",
                      static_cast<double>(radius), static_cast<double>(extent));
        return buf;
    }
    return "";
}

long long count_close_pairs(const ClothModel& model, const std::vector<Vec3>& x, float radius, float distance) {
    if (x.size() != model.positions.size() || !(distance > 0.0f)) return 0;
    const float ex = kSelfRestExclusion * 2.0f * radius;
    const float ex2 = ex * ex, d2max = distance * distance;
    const float inv = 1.0f / distance;
    auto key = [](const Cell& c) {
        return (static_cast<uint64_t>(static_cast<uint32_t>(c.x)) << 42) ^
               (static_cast<uint64_t>(static_cast<uint32_t>(c.y)) << 21) ^ static_cast<uint32_t>(c.z);
    };
    std::unordered_map<uint64_t, std::vector<int>> grid;
    std::vector<Cell> cells(x.size());
    for (size_t i = 0; i < x.size(); ++i) {
        cells[i] = cell_of(x[i], inv);
        grid[key(cells[i])].push_back(static_cast<int>(i));
    }
    long long pairs = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const Cell q{cells[i].x + dx, cells[i].y + dy, cells[i].z + dz};
                    auto it = grid.find(key(q));
                    if (it == grid.end()) continue;
                    for (int j : it->second) {
                        if (j <= static_cast<int>(i)) continue;
                        const Cell& cj = cells[j];
                        if (cj.x != q.x || cj.y != q.y || cj.z != q.z) continue;
                        const Vec3 d = x[i] - x[j];
                        if (!(dot(d, d) < d2max)) continue;
                        const Vec3 r = model.positions[i] - model.positions[j];
                        if (dot(r, r) < ex2) continue;
                        ++pairs;
                    }
                }
    }
    return pairs;
}

}  // namespace drape
