// The scene's one collider list (drape/scene_colliders.h) and the integrate's part of it.
#include "drape/scene_colliders.h"

#include "common/constraint_math.h"
#include "drape/collider_surface.h"

namespace drape {

Collider builtin_sphere(const SimParams& p) {
    Collider c = sphere_collider(p.sphere_center, p.sphere_radius);
    c.resolve = ColliderResolve::BeforeSolve;
    return c;
}

Collider builtin_ground() { return plane_collider(0.0f, ColliderResolve::BeforeSolve); }

std::vector<Collider> scene_colliders(const SimParams& p) {
    std::vector<Collider> out;
    out.reserve(p.colliders.size() + 2);
    if (p.sphere) out.push_back(builtin_sphere(p));
    out.insert(out.end(), p.colliders.begin(), p.colliders.end());
    if (p.ground) out.push_back(builtin_ground());
    return out;
}

std::vector<Collider> after_solve_colliders(const SimParams& p) {
    std::vector<Collider> out;
    for (const Collider& c : p.colliders)  // the sphere and ground are resolved before
        if (c.resolve == ColliderResolve::AfterSolve) out.push_back(c);
    return out;
}

std::vector<std::string> scene_collider_names(const SimParams& p) {
    std::vector<std::string> out;
    if (p.sphere) out.push_back("Sphere");
    for (size_t k = 0; k < p.colliders.size(); ++k) out.push_back(collider_name(p.colliders[k], k));
    if (p.ground) out.push_back("Ground");
    return out;
}

namespace {

int count_before_solve(const SimParams& p) {
    int n = 0;
    for (const Collider& c : scene_colliders(p)) n += c.resolve == ColliderResolve::BeforeSolve ? 1 : 0;
    return n;
}

}  // namespace

std::string validate_integrate_colliders(const SimParams& p) {
    if (count_before_solve(p) <= kMaxIntegrateColliders) return "";
    return "at most " + std::to_string(kMaxIntegrateColliders) +
           " colliders resolved before the solve, the sphere and the ground included";
}

void set_integrate_colliders(const SimParams& p, SubstepConsts& c) {
    c.num_integrate_colliders = 0;
    for (const Collider& col : scene_colliders(p)) {
        if (col.resolve != ColliderResolve::BeforeSolve || c.num_integrate_colliders == kMaxIntegrateColliders)
            continue;  // (validate_params refuses more)
        IntegrateCollider& s = c.integrate_colliders[c.num_integrate_colliders++];
        s.type = static_cast<int32_t>(col.type);
        s.center = col.center;
        s.radius = col.radius;
        // The seed's sums: radius + thickness for the sphere, 0 + thickness (exactly the
        // thickness) for the ground.
        s.reach = (col.type == ColliderType::Sphere ? col.radius : col.center.y) + p.thickness;
    }
}

}  // namespace drape
